package org.lass.gui;

import java.util.Objects;

import org.lass.sampling.LassSampler;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.RenderSession;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.RenderStats;
import org.lass.scene.Renderer;
import org.lass.scene.SceneLoader;
import org.lass.scene.SceneSettings;

/**
 * Runs preview renders one at a time on a background thread, into a {@link PreviewModel}.
 * Starting a render cancels the one running and waits for it to stop before loading the next
 * scene; {@link #shutdown()} cancels and waits, so no render thread outlives the window.
 * Pure Java: usable headless.
 */
public final class PreviewRenderer {
    private final PreviewModel model;
    private Job current;

    /** A renderer for {@code model}; the model's cancel request stops the running render. */
    public PreviewRenderer(PreviewModel model) {
        this.model = Objects.requireNonNull(model, "model");
        model.setCancelAction(this::cancel);
    }

    public PreviewModel model() {
        return model;
    }

    /** Cancels the running render (if any) and starts {@code request} once it stopped. */
    public synchronized void start(PreviewRequest request) {
        Objects.requireNonNull(request, "request");
        if (request.scene() == null) {
            throw new IllegalArgumentException("no scene chosen to render");
        }
        Job previous = current;
        if (previous != null) {
            previous.cancel();
        }
        current = new Job(request, previous);
        current.start();
    }

    /** Asks the running render to stop after its current buckets; returns at once. */
    public synchronized void cancel() {
        if (current != null) {
            current.cancel();
        }
    }

    /** Whether a render thread is alive. */
    public synchronized boolean busy() {
        return current != null && current.isAlive();
    }

    /**
     * Waits until the current render ended, at most {@code millis} (0: forever); true when it
     * ended.
     */
    public boolean awaitIdle(long millis) throws InterruptedException {
        Job job;
        synchronized (this) {
            job = current;
        }
        if (job == null) {
            return true;
        }
        job.join(millis);
        return !job.isAlive();
    }

    /** Cancels the running render and waits for its thread to end. */
    public void shutdown() throws InterruptedException {
        Job job;
        synchronized (this) {
            job = current;
        }
        if (job != null) {
            job.cancel();
            job.join();
        }
    }

    private final class Job extends Thread {
        private final PreviewRequest request;
        private final Job previous;
        private volatile boolean cancelled;
        private volatile RenderSession session;

        Job(PreviewRequest request, Job previous) {
            super("lass-preview-render");
            this.request = request;
            this.previous = previous;
        }

        void cancel() {
            cancelled = true;
            RenderSession s = session;
            if (s != null) {
                s.cancel();
            }
        }

        @Override
        public void run() {
            if (previous != null) {
                try {
                    previous.join();
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    return;
                }
            }
            if (cancelled) {
                return;
            }
            model.renderStarted();
            model.setTitle(request.scene().getFileName() + " - " + request.policy().describe());
            model.setNote(request.policy().note());
            RenderSession s = null;
            try {
                LassSampler.register();
                LoadedScene scene = SceneLoader.load(request.scene());
                scene.apply(request.renderOptions());
                SceneSettings settings = scene.settings();
                PolicyFactory factory = request.policy().factory(settings.aaMin(), settings.aaMax());
                s = new RenderSession(request.policy().policyName(), factory).register();
                session = s;
                scene.apply(new RenderOptions().parameter(RenderSession.OPTION, s.id()));
                if (cancelled) {
                    model.renderFinished(null);
                    return;
                }
                SessionDisplay display = new SessionDisplay(model, s);
                RenderStats stats = Renderer.render(scene, display);
                display.bindFinal();
                model.renderFinished(new PreviewModel.Cost(s.primarySamplesPerPixel(), stats.totalRays(), s.counters()));
            } catch (RuntimeException | LinkageError e) {
                model.renderFailed(oneLine(e));
            } finally {
                if (s != null) {
                    s.unregister();
                }
            }
        }
    }

    static String oneLine(Throwable e) {
        String message = e.getMessage();
        if (message == null || message.isBlank()) {
            message = e.toString();
        }
        return message.replaceAll("\\s*[\\r\\n]+\\s*", " ").trim();
    }
}
