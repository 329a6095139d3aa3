package org.lass.render;

import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Path;

import org.lass.sampling.LassSampler;
import org.lass.sampling.LearnBuckets;
import org.lass.sampling.QualityProbes;
import org.lass.sampling.QualityTarget;
import org.lass.sampling.SamplerSettings;
import org.lass.sampling.WaveControl;
import org.lass.sampling.WavePolicy;
import org.lass.sampling.RenderCounters;
import org.lass.sampling.RenderSession;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.RenderStats;
import org.lass.scene.Renderer;
import org.lass.scene.SceneLoader;
import org.lass.scene.SceneSettings;
import org.lass.scene.SunflowLog;
import org.sunflow.core.Display;

/**
 * A render of some buckets of a frame of a {@link RenderJob}, for distributed renders
 * ({@code lass spark}): the driver checks the job and the scene once ({@link #plan}), each task
 * renders its buckets with the same settings ({@link #render}), built from {@link #taskJob} and the
 * task's own copies of the scene and model. Always lass's sampler: without a lass policy,
 * {@code contrast}, which equals Sunflow's bucket sampler bit for bit.
 */
public final class BucketRender {
    /** Flags of {@code lass render} that make no sense for a distributed render. */
    private static final String UNSUPPORTED = "--train, --heatmap, --reference, --preview, -buildonly, -ipr, -showaa";

    /** What a task renders: a plain render's buckets, or {@code --learn}'s buckets after the driver learned. */
    public enum Stage {
        /** The job's policy (or model). */
        RENDER,
        /**
         * {@code --learn}'s buckets: the model the driver learned (shipped as a file) at its cutoff,
         * or Sunflow's rule when the learning fell back, taking the driver's patches' samples.
         */
        LEARNED,
        /**
         * A wave of {@code --quality}'s buckets after the driver learned: the wave's policy
         * ({@link WaveSetting}), taking the driver's patches' samples, with the probes on (each
         * bucket's come back to the driver).
         */
        WAVE
    }

    /**
     * A wave's policy as it travels to the tasks: which family and its setting ({@link WavePolicy}),
     * the model being the task's copy of the one the driver learned or matched.
     *
     * @param kind the model, Sunflow's rule or full depth
     * @param setting the model's cutoff, the rule's contrast scale, or NaN for full depth
     */
    public record WaveSetting(QualityTarget.Kind kind, double setting) implements java.io.Serializable {
        private static final long serialVersionUID = 1L;

        /** The wave's policy, as the summary names it (the local render's wave log writes the same settings). */
        public String describe(float contrast) {
            return switch (kind) {
                case LEARNED -> String.format(java.util.Locale.ROOT, "cutoff %.4g", setting);
                case RULE -> String.format(java.util.Locale.ROOT, "contrast %s x %.4g", SummaryText.trimmed(contrast),
                    setting);
                case FULL -> "full depth";
            };
        }
    }

    /**
     * What travels to the tasks: the job without its files (the scene and the model are the task's
     * copies, no image is written there).
     *
     * @param policy the job's policy, its model file left out
     */
    public record TaskJob(ImageSettings image, PolicyChoice policy, LabelSettings labels, TrainingSettings training)
        implements java.io.Serializable {
        private static final long serialVersionUID = 1L;
    }

    private final RenderJob job;
    private Stage stage = Stage.RENDER;
    private WaveSetting wave;
    private int frame = SceneLoader.DEFAULT_FRAME;
    private int requestedPatches;
    private int tracedPatches;
    private LassRun driverRun;
    private LoadedScene driverScene;

    private BucketRender(RenderJob job) {
        this.job = job;
    }

    /** The driver's render of {@code job}; settings a distributed render cannot take are a {@link UsageException}. */
    public static BucketRender of(RenderJob job) {
        return new BucketRender(check(job, Stage.RENDER));
    }

    /** The job's settings for the tasks. */
    public TaskJob taskJob() {
        PolicyChoice p = job.policy();
        PolicyChoice shipped = p instanceof PolicyChoice.Learned l ? l.withModel(null)
            : p instanceof PolicyChoice.Match m ? m.withModel(null) : p;
        return new TaskJob(job.image(), shipped, job.labels(), job.training());
    }

    /**
     * A task's render: the driver's settings, with the scene and the model read from the task's
     * own copies and the given number of render threads; no image file.
     */
    public static BucketRender forTask(TaskJob task, Path sceneFile, Path modelFile, int threads) {
        return forTask(task, sceneFile, modelFile, threads, Stage.RENDER, 0, null, SceneLoader.DEFAULT_FRAME, 0, 0);
    }

    /**
     * A task of one {@link Stage}; for {@link Stage#LEARNED}, {@code modelFile} is the model the
     * driver learned and {@code cutoff} its cutoff (a null model: Sunflow's rule); for {@link
     * Stage#WAVE}, {@code wave} is the wave's policy (and {@code modelFile} the driver's model when it
     * is the model's); for both, the first {@code tracedPatches} of {@code requestedPatches} patches
     * are the driver's.
     */
    public static BucketRender forTask(TaskJob task, Path sceneFile, Path modelFile, int threads, Stage stage,
                                       double cutoff, WaveSetting wave, int frame, int requestedPatches,
                                       int tracedPatches) {
        if ((stage == Stage.WAVE) != (wave != null)) {
            throw new IllegalArgumentException("a wave's policy exactly for a wave's task: " + stage + ", " + wave);
        }
        PolicyChoice policy = task.policy();
        LabelSettings labels = task.labels();
        TrainingSettings training = task.training();
        if (stage == Stage.LEARNED || stage == Stage.WAVE) {
            Backend backend = policy instanceof PolicyChoice.Learn l ? l.backend()
                : policy instanceof PolicyChoice.Match m ? m.backend() : null;
            training = new TrainingSettings(training.classifier(), training.folds(), training.seed(), training.balance(),
                training.maxInstances(), training.selectJ48(), null, training.features());
            boolean model = stage == Stage.LEARNED ? modelFile != null : wave.kind() == QualityTarget.Kind.LEARNED;
            if (model && modelFile == null) {
                throw new IllegalArgumentException("a wave of the model needs the driver's model file");
            }
            if (!model) {
                // The rule's session; a wave's task swaps in its own policy before it renders.
                policy = new PolicyChoice.BuiltIn(org.lass.sampling.Policies.CONTRAST);
                labels = labels.withThreshold(null);
            } else {
                policy = new PolicyChoice.Learned(modelFile, stage == Stage.WAVE ? wave.setting() : cutoff, backend);
            }
        } else if (policy instanceof PolicyChoice.Learned l) {
            policy = l.withModel(modelFile);
        } else if (policy instanceof PolicyChoice.Match m) {
            policy = m.withModel(modelFile);
        }
        RenderJob job = new RenderJob(sceneFile, null, task.image().withThreads(threads), policy, labels, training,
            Outputs.NONE);
        BucketRender render = new BucketRender(check(job, stage));
        render.stage = stage;
        render.wave = wave;
        render.frame = frame;
        render.requestedPatches = requestedPatches;
        render.tracedPatches = tracedPatches;
        return render;
    }

    /** Refuses what a distributed render cannot do; the job with lass's sampler (contrast without a lass policy). */
    private static RenderJob check(RenderJob job, Stage stage) {
        ImageSettings r = job.image();
        Outputs o = job.outputs();
        if (job.policy() instanceof PolicyChoice.Train || o.heatmap() != null || o.reference() != null || r.buildOnly()
            || "ipr".equals(r.sampler()) || r.showAntiAliasing()) {
            throw new UsageException("lass spark does not take " + UNSUPPORTED + " (render locally for those)");
        }
        RenderJob.Frames frames = job.frames();
        if (frames != null && stage == Stage.RENDER) {
            int start = frames.start();
            int end = frames.end();
            if (start > end || start < 0 || (long) end - start >= RenderJob.Frames.MAX) {
                throw new UsageException("-anim " + start + " " + end + ": give 0 <= START <= END, at most "
                    + RenderJob.Frames.MAX + " frames");
            }
            if (job.policy() instanceof PolicyChoice.Learn l) {
                throw new UsageException("lass spark does not take " + (l.quality() != null ? "--quality without"
                    + " --adaptive MODEL" : "--learn") + " with -anim yet: learn on one frame with --save-model, then"
                    + " lass spark -anim ... --adaptive MODEL" + (l.quality() != null ? " --quality DB" : ""));
            }
            if (o.image() != null && start < end && !o.image().getFileName().toString().contains("#")) {
                throw new UsageException("-anim writes one image per frame: put a # for the frame number in -o's file"
                    + " name, e.g. -o frame.#.png");
            }
        }
        if (r.sampler() != null && !r.sampler().equals(LassSampler.NAME) && !r.sampler().equals("bucket")) {
            throw new UsageException("lass spark renders with lass's bucket sampler, not -sampler " + r.sampler());
        }
        RenderJob checked = job.withImage(r.withSampler(null));
        if (!checked.usesLassSampler()) {
            checked = checked.withPolicy(new PolicyChoice.BuiltIn(org.lass.sampling.Policies.CONTRAST));
        }
        new LassRun(checked).validate();
        return checked;
    }

    /** The scene file given. */
    public Path scene() {
        return job.scene();
    }

    /** The model file of {@code --adaptive}, or null. */
    public Path model() {
        PolicyChoice p = job.policy();
        return p instanceof PolicyChoice.Learned l ? l.model() : p instanceof PolicyChoice.Match m ? m.model() : null;
    }

    /** The image file of {@code -o}, or null. */
    public Path output() {
        return job.outputs().image();
    }

    /** The frames to render: {@code -anim}'s range, or Sunflow's default frame. */
    public int[] frames() {
        RenderJob.Frames a = job.frames();
        if (a == null) {
            return new int[] {SceneLoader.DEFAULT_FRAME};
        }
        return java.util.stream.IntStream.rangeClosed(a.start(), a.end()).toArray();
    }

    /** Whether {@code -anim} was given. */
    public boolean animation() {
        return job.frames() != null;
    }

    /** The image file of one frame: {@code -o} with {@code -anim}'s # replaced by the frame number. */
    public Path output(int frameNumber) {
        return job.frames() == null ? output() : JobRunner.framePath(output(), frameNumber);
    }

    /** Sunflow's log verbosity asked for ({@code -v}). */
    public int verbosity() {
        return job.image().verbosity();
    }

    /** Whether {@code -progress} was given. */
    public boolean progress() {
        return job.image().progress();
    }

    /**
     * The render's geometry as the driver sees it: the scene loaded here (so a broken scene or a
     * model that does not fit fails before any task starts) and its buckets.
     *
     * @param settings the scene's settings with the flags applied
     * @param bucketsX buckets per row
     * @param bucketsY buckets per column
     * @param policy the policy name, as the summary shows it
     */
    public record Plan(SceneSettings settings, int bucketsX, int bucketsY, String policy) {
        public int buckets() {
            return bucketsX * bucketsY;
        }
    }

    /** Loads the scene, applies the flags and prepares lass's session once, as a task will; renders nothing. */
    public Plan plan(PrintStream err) {
        return plan(err, SceneLoader.DEFAULT_FRAME);
    }

    /** As {@link #plan(PrintStream)}, for one frame of {@code -anim}. */
    public Plan plan(PrintStream err, int frameNumber) {
        LoadedScene scene = SceneLoader.load(job.scene(), frameNumber);
        scene.apply(job.image().toRenderOptions().validate());
        String sceneSampler = scene.settings().sampler();
        if (!sceneSampler.equals("bucket") && !sceneSampler.equals(LassSampler.NAME)) {
            throw new UsageException("scene " + job.scene() + " asks for Sunflow's '" + sceneSampler + "' sampler;"
                + " lass spark renders with lass's bucket sampler (give -sampler bucket to render it that way)");
        }
        LassRun lass = new LassRun(job);
        lass.validate();
        boolean keep = false;
        try {
            RenderOptions options = lass.prepare(scene, err);
            scene.apply(options);
            SceneSettings s = scene.settings();
            String policy = lass.session().policyName();
            if (learning()) {
                driverRun = lass; // learns before the buckets' stage
                driverScene = scene;
                keep = true;
            }
            return new Plan(s, LearnBuckets.bucketsAlong(s.width(), s.bucketSize()),
                LearnBuckets.bucketsAlong(s.height(), s.bucketSize()), policy);
        } catch (IOException e) {
            throw new UncheckedIOException(e.getMessage(), e);
        } finally {
            if (!keep) {
                lass.abort();
            }
        }
    }

    /**
     * Whether the driver learns before the buckets' stages: {@code --learn}, or a render to a quality
     * ({@code --quality}, which learns, or with {@code --adaptive MODEL} matches that model).
     */
    public boolean learning() {
        return job.policy() instanceof PolicyChoice.Learn || quality();
    }

    /** Whether this is a render to a quality ({@code --quality}): its buckets render in waves, a stage each. */
    public boolean quality() {
        return job.policy() instanceof PolicyChoice.Learn l && l.quality() != null
            || job.policy() instanceof PolicyChoice.Match m && m.quality() != null;
    }

    /**
     * What the driver's learning produced.
     *
     * @param cutoff the cutoff the buckets refine at (ignored when the rule renders)
     * @param outcome what the buckets render with: the model, or Sunflow's rule because the probe or the
     *     match found the model would not pay
     * @param classifier the learned model's classifier and its options, or null when the probe stopped the
     *     learning before training
     * @param requestedPatches the patches the learning asked for
     * @param tracedPatches the patches it traced (their first ones), which the tasks trace again
     * @param seconds the driver's learning time, patches included
     */
    public record Learned(double cutoff, RenderResult.Outcome outcome, String classifier, int requestedPatches,
                          int tracedPatches, double seconds) {
        /** Whether the buckets render with Sunflow's rule (the learning fell back). */
        public boolean rule() {
            return outcome != RenderResult.Outcome.LEARNED;
        }
    }

    /**
     * On the driver of a {@code --learn} render, after {@link #plan}: the local render's learning
     * (its patches at full depth, the probe, training and the quality match) with no bucket, and
     * the model written to {@code modelFile} unless the buckets render with the rule.
     */
    public Learned learnOnDriver(Path modelFile, int bucketsX, int bucketsY) {
        RenderSession session = driverRun.session();
        session.onlyBuckets(bucketsX, bucketsY, new boolean[bucketsX * bucketsY]);
        long start = System.nanoTime();
        Renderer.render(driverScene, new org.lass.scene.CapturingDisplay());
        double seconds = (System.nanoTime() - start) / 1e9;
        int traced = session.fullDepthPhase() == null ? 0 : session.fullDepthPhase().buckets();
        boolean rule = driverRun.rendersWithRule();
        org.lass.model.ModelFile model = driverRun.learnedModel();
        if (!rule && model == null) {
            throw new IllegalStateException("the driver's learning ended without a model");
        }
        String classifier = null;
        if (model != null) {
            try {
                model.save(modelFile);
            } catch (IOException e) {
                throw new UncheckedIOException("cannot write the learned model: " + e.getMessage(), e);
            }
            classifier = model.info().provenance().classifierText();
        }
        RenderResult.Outcome outcome = model == null ? RenderResult.Outcome.RULE_BY_PROBE
            : rule ? RenderResult.Outcome.RULE_BY_MATCH : RenderResult.Outcome.LEARNED;
        return new Learned(driverRun.cutoff(), outcome, classifier, driverRun.learnPatches(), traced, seconds);
    }

    /**
     * On the driver of a render to a quality, after {@link #learnOnDriver}: each wave's buckets by
     * position ({@code bx + by * bucketsX}), cut as the local render cuts them; one wave of every
     * bucket when the held-out patches sent the image to full depth (the local render has no waves then).
     */
    public int[][] waves() {
        SamplerSettings s = driverRun.session().settings();
        if (driverRun.waves() != null) {
            return LassSampler.waveBuckets(s);
        }
        int bucketsX = LearnBuckets.bucketsAlong(s.imageWidth, s.bucketSize);
        int[] all = new int[bucketsX * LearnBuckets.bucketsAlong(s.imageHeight, s.bucketSize)];
        for (int b = 0; b < all.length; b++) {
            all[b] = b;
        }
        return new int[][] {all};
    }

    /**
     * Whether the buckets render in waves, after {@link #learnOnDriver}: false when the held-out
     * patches sent the image to full depth (one stage of every bucket, as the local render has one phase).
     */
    public boolean inWaves() {
        return driverRun.waves() != null;
    }

    /**
     * The policy of wave {@code wave} of {@link #waves}: the learning's own wave control, told the
     * probes' totals over the buckets whose probes {@link #addProbes} took so far, as the local
     * render tells it before each wave (call it once a wave, in order, skipping empty waves as the
     * local render does).
     */
    public WaveSetting wavePolicy(int wave) {
        WaveControl control = driverRun.waves();
        if (control == null) {
            return new WaveSetting(QualityTarget.Kind.FULL, Double.NaN);
        }
        RenderSession session = driverRun.session();
        WavePolicy policy = control.policy(wave, session.probes().totals(), session.settings());
        return new WaveSetting(policy.kind(), policy.setting());
    }

    /** Takes the probes of a wave's task ({@link Rendered#probes}), in any order: the totals sum in bucket order. */
    public void addProbes(java.util.List<QualityProbes.Bucket> buckets) {
        QualityProbes probes = driverRun.session().probes();
        for (QualityProbes.Bucket b : buckets) {
            probes.add(b);
        }
    }

    /** The render's contrast threshold, as the waves' rule scales it. */
    public float contrast() {
        return driverRun.session().settings().contrast;
    }

    /**
     * What a render to a quality chose and what the probes its tasks sent back measured of the whole
     * image, as a local render reports it; after the last wave.
     */
    public RenderResult.Quality qualityResult() {
        return driverRun.describeQuality();
    }

    /** {@code --save-model}'s file, or null. */
    public Path saveModelTarget() {
        return job.outputs().savedModel();
    }

    /** Ends the driver's part of a {@code --learn} render (releases its session). */
    public void finishDriver() {
        if (driverRun != null) {
            driverRun.abort();
            driverRun = null;
        }
    }

    /**
     * What one task's render produced besides its pixels.
     *
     * @param stats Sunflow's ray counters and the wall time of the render call
     * @param counters lass's sampler counters (samples taken, nodes refined per level)
     * @param probes each bucket's probes for a wave's task ({@link Stage#WAVE}), else null
     */
    public record Rendered(RenderStats stats, RenderCounters counters, java.util.List<QualityProbes.Bucket> probes) {
    }

    /**
     * Renders the buckets marked in {@code mask} into {@code display} (a task's flags, see
     * {@link #forTask}). Several calls may run at once in one JVM.
     */
    public Rendered render(int bucketsX, int bucketsY, boolean[] mask, Display display) {
        SunflowLog.install();
        LassSampler.register();
        LassRun lass = new LassRun(job);
        lass.validate();
        try {
            LoadedScene scene = SceneLoader.load(job.scene(), frame);
            scene.apply(job.image().toRenderOptions().validate());
            scene.apply(lass.prepare(scene, System.err));
            RenderSession session = lass.session();
            session.onlyBuckets(bucketsX, bucketsY, mask);
            if (stage != Stage.RENDER && tracedPatches > 0) {
                session.reusePatches(requestedPatches, tracedPatches);
            }
            if (stage == Stage.WAVE) {
                if (wave.kind() != QualityTarget.Kind.LEARNED) {
                    session.renderWith(wave.kind() == QualityTarget.Kind.RULE ? WavePolicy.rule(wave.setting())
                        : WavePolicy.full());
                }
                session.probing(QualityProbes.forImage(lass.grid()));
            }
            RenderStats stats = Renderer.render(scene, display);
            return new Rendered(stats, session.counters(), stage == Stage.WAVE ? session.probes().buckets() : null);
        } catch (IOException e) {
            throw new UncheckedIOException(e.getMessage(), e);
        } finally {
            lass.abort();
        }
    }

    /** The policy as the summary shows it: the policy name, or the model file. */
    public String describe() {
        PolicyChoice p = job.policy();
        return p instanceof PolicyChoice.Learn ? "learned in the render" : model() != null ? "learned (" + model() + ")"
            : p instanceof PolicyChoice.BuiltIn b ? String.valueOf(b.policy()) : "null";
    }
}
