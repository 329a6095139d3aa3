package org.lass.render;

import java.io.PrintStream;
import java.nio.file.Path;

import org.lass.learning.QualityTarget;
import org.lass.sampling.QualityProbes;
import org.lass.sampling.RenderCounters;
import org.lass.sampling.WavePolicy;
import org.lass.scene.RenderStats;
import org.lass.scene.SceneLoader;
import org.lass.scene.SceneSettings;
import org.sunflow.core.Display;

/**
 * A render of some buckets of a frame of a {@link RenderJob}, for distributed renders
 * ({@code lass spark}): the driver checks the job and the scene once ({@link #plan}), each task
 * renders its buckets with the same settings ({@link #render}), built from {@link #taskJob} and the
 * task's own copies of the scene and model. Always lass's sampler: without a lass policy,
 * {@code contrast}, which equals Sunflow's bucket sampler bit for bit. This is the public face
 * (the job, what travels, the accessors); the work is {@link SparkJobCheck}'s (what a distributed
 * render refuses), {@link SparkDriver}'s (the plan and the learning), {@link DriverWaves}' (the
 * waves' settings) and {@link BucketTask}'s (a task's job and render).
 */
public final class BucketRender {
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
    public record WaveSetting(WavePolicy.Kind kind, double setting) implements java.io.Serializable {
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
    /** The driver's plan and learning ({@link #plan}, {@link #learnOnDriver}). */
    private final SparkDriver driver;
    /** The task's render of its buckets ({@link #render}). */
    private final BucketTask task;

    private BucketRender(RenderJob job, Stage stage, WaveSetting wave, int frame, int requestedPatches,
                         int tracedPatches) {
        this.job = job;
        this.driver = new SparkDriver(job);
        this.task = new BucketTask(job, stage, wave, frame, requestedPatches, tracedPatches);
    }

    /** The driver's render of {@code job}; settings a distributed render cannot take are a {@link UsageException}. */
    public static BucketRender of(RenderJob job) {
        return new BucketRender(SparkJobCheck.check(job, Stage.RENDER), Stage.RENDER, null, SceneLoader.DEFAULT_FRAME,
            0, 0);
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
        RenderJob job = BucketTask.jobFor(task, sceneFile, modelFile, threads, stage, cutoff, wave);
        return new BucketRender(SparkJobCheck.check(job, stage), stage, wave, frame, requestedPatches, tracedPatches);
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
        return driver.plan(err, frameNumber, learning());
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
        return driver.learn(modelFile, bucketsX, bucketsY);
    }

    /**
     * On the driver of a render to a quality, after {@link #learnOnDriver}: each wave's buckets by
     * position ({@code bx + by * bucketsX}), cut as the local render cuts them; one wave of every
     * bucket when the held-out patches sent the image to full depth (the local render has no waves then).
     */
    public int[][] waves() {
        return driver.waves().buckets();
    }

    /**
     * Whether the buckets render in waves, after {@link #learnOnDriver}: false when the held-out
     * patches sent the image to full depth (one stage of every bucket, as the local render has one phase).
     */
    public boolean inWaves() {
        return driver.waves().inWaves();
    }

    /**
     * The policy of wave {@code wave} of {@link #waves}: the learning's own wave control, told the
     * probes' totals over the buckets whose probes {@link #addProbes} took so far, as the local
     * render tells it before each wave (call it once a wave, in order, skipping empty waves as the
     * local render does).
     */
    public WaveSetting wavePolicy(int wave) {
        return driver.waves().policy(wave);
    }

    /** Takes the probes of a wave's task ({@link RenderedBuckets#probes}), in any order: the totals sum in bucket order. */
    public void addProbes(java.util.List<QualityProbes.Bucket> buckets) {
        driver.waves().addProbes(buckets);
    }

    /** The render's contrast threshold, as the waves' rule scales it. */
    public float contrast() {
        return driver.waves().contrast();
    }

    /**
     * What a render to a quality chose and what the probes its tasks sent back measured of the whole
     * image, as a local render reports it; after the last wave.
     */
    public RenderResult.Quality qualityResult() {
        return driver.waves().quality();
    }

    /** {@code --save-model}'s file, or null. */
    public Path saveModelTarget() {
        return job.outputs().savedModel();
    }

    /** Ends the driver's part of a {@code --learn} render (releases its session). */
    public void finishDriver() {
        driver.finish();
    }

    /**
     * What one task's render produced besides its pixels.
     *
     * @param stats Sunflow's ray counters and the wall time of the render call
     * @param counters lass's sampler counters (samples taken, nodes refined per level)
     * @param probes each bucket's probes for a wave's task ({@link Stage#WAVE}), else null
     */
    public record RenderedBuckets(RenderStats stats, RenderCounters counters, java.util.List<QualityProbes.Bucket> probes) {
    }

    /**
     * Renders the buckets marked in {@code mask} into {@code display} (a task's flags, see
     * {@link #forTask}). Several calls may run at once in one JVM.
     */
    public RenderedBuckets render(int bucketsX, int bucketsY, boolean[] mask, Display display) {
        return task.render(bucketsX, bucketsY, mask, display);
    }

    /** The policy as the summary shows it: the policy name, or the model file. */
    public String describe() {
        PolicyChoice p = job.policy();
        return p instanceof PolicyChoice.Learn ? "learned in the render" : model() != null ? "learned (" + model() + ")"
            : p instanceof PolicyChoice.BuiltIn b ? String.valueOf(b.policy()) : "null";
    }
}
