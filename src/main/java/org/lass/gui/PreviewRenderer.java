package org.lass.gui;

import java.io.IOException;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.ConcurrentHashMap;
import java.util.function.Consumer;

import org.lass.features.FeatureSchema;
import org.lass.features.LabelRule;
import org.lass.metrics.ImageBuffer;
import org.lass.model.ModelFile;
import org.lass.model.RefineClassifier;
import org.lass.render.Io;
import org.lass.render.Outputs;
import org.lass.render.RenderJob;
import org.lass.render.RenderResult;
import org.lass.render.Rendered;
import org.lass.sampling.LearnedPolicy;
import org.lass.sampling.Policies;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.RenderSession;
import org.lass.sampling.SamplerSettings;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderStats;
import org.lass.scene.SunflowLog;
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
    private final Map<PreviewModel, RenderResult> results = new ConcurrentHashMap<>();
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

    /**
     * The typed result of the last render into {@code target} that ran to its end (done or
     * cancelled), as {@code lass render} of the same job gives it; null before one, or after a failure.
     */
    public RenderResult result(PreviewModel target) {
        return results.get(target);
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
            results.remove(target);
            LearnPreview[] learn = new LearnPreview[1];
            SessionDisplay[] display = new SessionDisplay[1];
            // The window's console owns Sunflow's log: the job renders at the verbosity chosen there.
            SunflowLog sunflowLog = SunflowLog.install();
            int verbosity = sunflowLog.verbosity();
            Path savedModel = null;
            try {
                if (choice.isLearn()) {
                    // The model the render learns, for the inspector (render's --save-model; the pixels are the same).
                    savedModel = Files.createTempFile("lass-preview-", ".model");
                }
                Path modelFile = savedModel;
                Io io = new Io(new PrintStream(OutputStream.nullOutputStream()), sunflowLog.stream());
                RenderJob.Viewer viewer = new RenderJob.Viewer() {
                    @Override
                    public RenderJob.View open(LoadedScene scene, RenderSession s, ImageBuffer reference, String name) {
                        session = s;
                        progressive = s == null;
                        learn[0] = LearnPreview.watch(s, target);
                        display[0] = new SessionDisplay(target, s);
                        if (cancelled) {
                            cancel();
                        }
                        log.accept("rendering " + request.sceneName() + " with " + choice.describe());
                        return new PreviewView(display[0]);
                    }

                    @Override
                    public boolean ownsTheLog() {
                        return true;
                    }
                };
                Ran ran;
                if (request.source() != null) {
                    ran = request.source().withFile(file -> renderJob(request, file, verbosity, modelFile, io, viewer));
                } else {
                    ran = renderJob(request, request.scene(), verbosity, modelFile, io, viewer);
                }
                progressive = false;
                Rendered rendered = ran.rendered();
                if (rendered == null) {
                    target.renderFinished(null);
                    return;
                }
                display[0].bindFinal();
                RenderResult result = rendered.render();
                RenderSession s = rendered.session();
                target.renderFinished(new PreviewModel.Cost(result.lass() != null ? result.lass().gridSamplesPerPixel()
                        : result.samples().primarySamplesPerPixel(), result.samples().totalRays(),
                        s == null ? null : s.counters()));
                RenderResult.Learning learning = result.lass() == null ? null : result.lass().learning();
                if (learning != null) {
                    target.setPhase(LearnPreview.summary(learning));
                }
                results.put(target, result);
                if (s != null && target.state() == PreviewModel.RenderState.DONE
                        && (learn[0] == null || !learn[0].renderedInWaves())) {
                    contexts.put(target, Context.of(rendered, ran.job(), choice, learn[0]));
                }
                log.accept(target.statusText());
            } catch (IOException | RuntimeException | LinkageError e) {
                String reason = oneLine(e);
                target.renderFailed(reason);
                log.accept("error: " + reason);
            } finally {
                progressive = false;
                session = null;
                if (savedModel != null) {
                    try {
                        Files.deleteIfExists(savedModel);
                    } catch (IOException ignored) {
                        // a temporary file the system cleans
                    }
                }
            }
        }

        private Ran renderJob(PreviewRequest request, Path file, int verbosity, Path savedModel, Io io,
                RenderJob.Viewer viewer) {
            RenderJob job = request.job(file);
            job = job.withImage(job.image().withVerbosity(verbosity));
            if (savedModel != null) {
                job = job.withOutputs(new Outputs(null, null, null, savedModel, null));
            }
            List<Rendered> frames = job.render(io, viewer, r -> { }, true);
            return new Ran(job, frames.isEmpty() ? null : frames.get(0));
        }
    }

    /** A job and its frame (null when it rendered none: cancelled before it began). */
    private record Ran(RenderJob job, Rendered rendered) {
    }

    /** Where the job's pixels go: the window's model; the job's end is read from its result. */
    private record PreviewView(SessionDisplay display) implements RenderJob.View {
        @Override
        public void renderFailed(String message) {
            // the job's exception says it, and the render thread shows it
        }

        @Override
        public void renderFinished(RenderStats stats) {
            // the result's figures are shown once the job returned
        }

        @Override
        public void awaitClosed() {
            // the window stays open whatever the render
        }

        @Override
        public boolean waitsForClose() {
            return false;
        }
    }

    /** A finished render, as the inspector needs it: its scene, grid, and the policy each bucket rendered with. */
    private static final class Context implements PixelInspector.Source {
        private final LoadedScene scene;
        private final SamplerSettings settings;
        private final String name;
        private final PolicyFactory factory;
        private final RefineClassifier classifier;
        private final FeatureSchema schema;
        private final LabelRule rule;

        private Context(LoadedScene scene, SamplerSettings settings, String name, PolicyFactory factory,
                RefineClassifier classifier, FeatureSchema schema, LabelRule rule) {
            this.scene = scene;
            this.settings = settings;
            this.name = name;
            this.factory = factory;
            this.classifier = classifier;
            this.schema = schema;
            this.rule = rule;
        }

        /**
         * The inspector's view of a render of {@code job}: a built-in policy with the job's label rule; a
         * model with the cutoff the result reports; a learning render with the policy its learning handed
         * the buckets (Sunflow's rule when it fell back) and the model it saved.
         */
        static Context of(Rendered rendered, RenderJob job, PolicyChoice choice, LearnPreview learn) throws IOException {
            LabelRule rule = job.labelRule();
            RenderResult.Session lass = rendered.render().lass();
            SamplerSettings settings = rendered.session().settings();
            org.lass.render.PolicyChoice p = job.policy();
            if (learn != null) {
                RenderResult.Learning learning = lass.learning();
                if (learning == null || learning.outcome() != RenderResult.Outcome.LEARNED
                        || learn.learnedFactory() == null) {
                    String why = learning != null && learning.outcome() == RenderResult.Outcome.RULE_BY_MATCH
                            ? "the model was not cheaper" : "learning would not pay for itself";
                    return new Context(rendered.scene(), settings, "Sunflow's contrast rule (" + why + ")",
                            learn.learnedFactory() != null ? learn.learnedFactory() : Policies.CONTRAST.factory(rule),
                            null, null, rule);
                }
                String saved = rendered.render().files().model();
                ModelFile model = saved != null ? ModelFile.load(Path.of(saved))
                        : p instanceof org.lass.render.PolicyChoice.Match m ? ModelFile.load(m.model()) : null;
                String name = choice.isLearn() ? "learned in the render (cutoff " + lass.cutoff()
                        + "; its learning patches end at full depth)" : choice.describe() + " (cutoff " + lass.cutoff() + ")";
                return new Context(rendered.scene(), settings, name, learn.learnedFactory(),
                        model == null ? null : model.backend(true), model == null ? null : model.schema(), rule);
            }
            if (p instanceof org.lass.render.PolicyChoice.Learned l) {
                ModelFile model = ModelFile.load(l.model());
                RefineClassifier backend = model.backend(true);
                PolicyFactory factory = LearnedPolicy.factory(model.schema(), backend, lass.cutoff(),
                        model.labels().levelScale(), model.labels().cutoffSpread());
                return new Context(rendered.scene(), settings, choice.describe() + " (cutoff " + lass.cutoff() + ")",
                        factory, backend, model.schema(), rule);
            }
            Policies builtIn = p instanceof org.lass.render.PolicyChoice.BuiltIn b ? b.policy() : Policies.CONTRAST;
            String name = builtIn == Policies.ORACLE ? "oracle (" + rule.kind().id() + " label, T " + rule.threshold()
                    + ")" : choice.describe();
            return new Context(rendered.scene(), settings, name, builtIn.factory(rule), null, null, rule);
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
            return factory;
        }

        @Override
        public String policyName(int bx, int by) {
            return name;
        }

        @Override
        public RefineClassifier classifier(int bx, int by) {
            return classifier;
        }

        @Override
        public FeatureSchema schema(int bx, int by) {
            return schema;
        }

        @Override
        public LabelRule rule() {
            return rule;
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
