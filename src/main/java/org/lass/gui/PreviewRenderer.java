package org.lass.gui;

import java.util.List;
import java.util.Objects;
import java.util.function.Consumer;

import org.lass.render.RenderResult;

/**
 * Runs the preview's Sunflow work one job at a time on a background thread: renders into a
 * {@link PreviewModel} (one, or several one after another for a comparison), builds of the
 * editor's text, and pixel inspections. Starting a render cancels the render running and waits
 * for it to stop; builds and inspections queue behind the job running. {@link #shutdown()}
 * cancels and waits, so no thread outlives the window. Each render is a {@link PreviewRun}; what
 * it left (its result, its inspectable render) is kept per model. Pure Java: usable headless.
 */
public final class PreviewRenderer {
    private final PreviewModel model;
    private final PreviewResults results = new PreviewResults();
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
        return results.inspectable(target);
    }

    /**
     * The typed result of the last render into {@code target} that ran to its end (done or
     * cancelled), as {@code lass render} of the same job gives it; null before one, or after a failure.
     */
    public RenderResult result(PreviewModel target) {
        return results.result(target);
    }


    /** One job: renders run one after another, or a task; it waits for the job before it. */
    private final class Job extends Thread {
        private final List<Step> steps;
        private final Runnable task;
        /** The job to wait for; dropped once it ended, or every job would keep all the ones before it. */
        private Job previous;
        private volatile boolean cancelled;
        private volatile PreviewRun running;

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
            PreviewRun run = running;
            if (run != null) {
                run.cancel();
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
                PreviewRun run = new PreviewRun(step.request(), step.model(), results, message -> log.accept(message),
                        () -> cancelled);
                running = run;
                run.run();
                running = null;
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
