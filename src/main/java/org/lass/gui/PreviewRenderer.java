package org.lass.gui;

import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.ConcurrentHashMap;
import java.util.function.Consumer;

import org.lass.features.FeatureSchema;
import org.lass.features.LabelRule;
import org.lass.model.RefineClassifier;
import org.lass.sampling.LassSampler;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.RenderSession;
import org.lass.sampling.SamplerSettings;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.RenderStats;
import org.lass.scene.Renderer;
import org.lass.scene.SceneSettings;
import org.sunflow.system.UI;

/**
 * Runs the preview's Sunflow work one job at a time on a background thread: renders into a
 * {@link PreviewModel} (one, or several one after another for a comparison), builds of the
 * editor's text, and pixel inspections. Starting a render cancels the render running and waits
 * for it to stop; builds and inspections queue behind the job running. {@link #shutdown()}
 * cancels and waits, so no thread outlives the window. Pure Java: usable headless.
 */
public final class PreviewRenderer {
    private final PreviewModel model;
    private final Map<PreviewModel, Context> contexts = new ConcurrentHashMap<>();
    private volatile Consumer<String> log = message -> { };
    private Job current;

    /** One render of a job: this request into this model. */
    public record Step(PreviewRequest request, PreviewModel model) {
        public Step {
            Objects.requireNonNull(request, "request");
            Objects.requireNonNull(model, "model");
            if (!request.hasScene()) {
                throw new IllegalArgumentException("no scene chosen to render");
            }
        }
    }

    /**
     * Returns {@code renderer}, a window's own renderer; throws when it is null, for a window
     * attached to a render driven elsewhere (it starts no render or build of its own).
     */
    static PreviewRenderer requireOwn(PreviewRenderer renderer) {
        if (renderer == null) {
            throw new IllegalStateException("this window shows a render driven elsewhere");
        }
        return renderer;
    }

    /** A renderer for {@code model}; the model's cancel request stops the running render. */
    public PreviewRenderer(PreviewModel model) {
        this.model = Objects.requireNonNull(model, "model");
        model.setCancelAction(this::cancel);
    }

    public PreviewModel model() {
        return model;
    }

    /** Where lass's own messages go (the console); called from the render thread. */
    public void log(Consumer<String> sink) {
        log = sink == null ? message -> { } : sink;
    }

    /** Cancels the running render (if any) and starts {@code request} into the model once it stopped. */
    public void start(PreviewRequest request) {
        Objects.requireNonNull(request, "request");
        startAll(List.of(new Step(request, model)));
    }

    /** Cancels the running render and renders the steps one after another (a comparison: fair timings). */
    public synchronized void startAll(List<Step> steps) {
        for (Step step : steps) {
            if (step.model() != model) {
                step.model().setCancelAction(this::cancel);
            }
        }
        Job previous = current;
        if (previous != null) {
            previous.cancel();
        }
        current = new Job(List.copyOf(steps), null, previous);
        current.start();
    }

    /** Runs {@code task} (Sunflow work: a build, an inspection) after the job running, without cancelling it. */
    public synchronized void submit(Runnable task) {
        current = new Job(List.of(), Objects.requireNonNull(task, "task"), current);
        current.start();
    }

    /** Asks the running render to stop after its current buckets; returns at once. */
    public synchronized void cancel() {
        if (current != null) {
            current.cancel();
        }
    }

    /** Whether a job thread is alive. */
    public synchronized boolean busy() {
        return current != null && current.isAlive();
    }

    /** Waits until every job ended, at most {@code millis} (0: forever); true when they did. */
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

    /** Cancels the running render and waits for every job thread to end. */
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

    /**
     * What the last complete lass render into {@code target} left for the inspector, or null
     * (none yet, or Sunflow's ipr sampler, which has no nodes).
     */
    public PixelInspector.Source inspectable(PreviewModel target) {
        return contexts.get(target);
    }

    private final class Job extends Thread {
        private final List<Step> steps;
        private final Runnable task;
        /** The job to wait for; dropped once it ended, or every job would keep all the ones before it. */
        private Job previous;
        private volatile boolean cancelled;
        private volatile RenderSession session;
        private volatile boolean progressive;

        Job(List<Step> steps, Runnable task, Job previous) {
            super(task == null ? "lass-preview-render" : "lass-preview-task");
            this.steps = steps;
            this.task = task;
            this.previous = previous;
        }

        void cancel() {
            if (task != null) {
                return;
            }
            cancelled = true;
            RenderSession s = session;
            if (s != null) {
                s.cancel();
            }
            if (progressive) {
                UI.taskCancel();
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
                previous = null;
            }
            if (task != null) {
                task.run();
                return;
            }
            for (Step step : steps) {
                if (cancelled) {
                    return;
                }
                render(step.request(), step.model());
            }
        }

        private void render(PreviewRequest request, PreviewModel target) {
            target.renderStarted();
            target.setTitle(request.sceneName() + " - " + request.policy().describe());
            target.setNote(request.policy().note());
            PolicyChoice choice = request.policy();
            target.setProgressive(choice.isIpr());
            contexts.remove(target);
            RenderSession s = null;
            try {
                LassSampler.register();
                LoadedScene scene = request.load();
                scene.apply(request.renderOptions());
                SceneSettings settings = scene.settings();
                LearnPreview learn = null;
                if (choice.isIpr()) {
                    scene.apply(new RenderOptions().sampler(PolicyChoice.IPR));
                    progressive = true;
                } else if (choice.isLearn()) {
                    learn = new LearnPreview(scene, target);
                    s = learn.session().register();
                } else {
                    s = new RenderSession(choice.policyName(), choice.factory(settings.aaMin(), settings.aaMax()))
                            .register();
                }
                session = s;
                if (s != null) {
                    scene.apply(new RenderOptions().parameter(RenderSession.OPTION, s.id()));
                }
                if (cancelled) {
                    target.renderFinished(null);
                    return;
                }
                log.accept("rendering " + request.sceneName() + " with " + choice.describe());
                SessionDisplay display = new SessionDisplay(target, s);
                RenderStats stats = Renderer.render(scene, display);
                progressive = false;
                display.bindFinal();
                target.renderFinished(new PreviewModel.Cost(s == null ? stats.primarySamplesPerPixel()
                        : s.primarySamplesPerPixel(), stats.totalRays(), s == null ? null : s.counters()));
                if (learn != null) {
                    target.setPhase(learn.summary());
                }
                if (s != null && target.state() == PreviewModel.RenderState.DONE) {
                    contexts.put(target, new Context(scene, s.settings(), choice, learn));
                }
                log.accept(target.statusText());
            } catch (RuntimeException | LinkageError e) {
                String reason = oneLine(e);
                target.renderFailed(reason);
                log.accept("error: " + reason);
            } finally {
                progressive = false;
                if (s != null) {
                    s.unregister();
                }
            }
        }
    }

    /** A finished render, as the inspector needs it. */
    private static final class Context implements PixelInspector.Source {
        private final LoadedScene scene;
        private final SamplerSettings settings;
        private final PolicyChoice choice;
        private final LearnPreview learn;
        private final PolicyFactory factory;

        Context(LoadedScene scene, SamplerSettings settings, PolicyChoice choice, LearnPreview learn) {
            this.scene = scene;
            this.settings = settings;
            this.choice = choice;
            this.learn = learn;
            this.factory = learn != null ? null : choice.factory(settings.minDepth, settings.maxDepth);
        }

        @Override
        public LoadedScene scene() {
            return scene;
        }

        @Override
        public SamplerSettings settings() {
            return settings;
        }

        @Override
        public PolicyFactory policy(int bx, int by) {
            if (learn != null) {
                return learn.learnedFactory();
            }
            return factory;
        }

        @Override
        public String policyName(int bx, int by) {
            if (learn != null) {
                return learn.fellBack() ? "Sunflow's contrast rule (learning would not pay for itself)"
                        : "learned in the render (cutoff " + learn.cutoff() + "; its learning patches end at full depth)";
            }
            return choice.describe();
        }

        @Override
        public RefineClassifier classifier(int bx, int by) {
            if (learn != null) {
                return learn.backend();
            }
            return choice.model() == null ? null : choice.model().backend(true);
        }

        @Override
        public FeatureSchema schema(int bx, int by) {
            if (learn != null) {
                return learn.trainedModel().schema();
            }
            return choice.model().schema();
        }

        @Override
        public LabelRule rule() {
            return new LabelRule(choice.label(), choice.threshold(), LabelRule.DEFAULT_LEVEL_SCALE);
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
