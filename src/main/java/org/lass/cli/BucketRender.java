package org.lass.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.List;

import org.lass.sampling.LassSampler;
import org.lass.sampling.LearnBuckets;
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

import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;

/**
 * A render of some buckets of a frame with {@code lass render}'s flags, for distributed renders
 * ({@code lass spark}): the driver checks the flags and the scene once ({@link #plan}), each task
 * renders its buckets with the same flags ({@link #render}). Always lass's sampler: without a
 * policy flag, {@code --policy contrast}, which equals Sunflow's bucket sampler bit for bit.
 */
public final class BucketRender {
    /** Flags of {@code lass render} that make no sense for a distributed render. */
    private static final String UNSUPPORTED = "--train, --heatmap, --reference, --preview, -buildonly, -ipr, -showaa";

    @Command(name = "lass spark")
    static final class Flags {
        @Mixin
        RenderFlags render = new RenderFlags();

        @Mixin
        LassFlags lass = new LassFlags();
    }

    /** What a task renders: a plain render's buckets, or {@code --learn}'s buckets after the driver learned. */
    public enum Stage {
        /** The flags' policy (or model). */
        RENDER,
        /**
         * {@code --learn}'s buckets: the model the driver learned (shipped as a file) at its cutoff,
         * or Sunflow's rule when the learning fell back, taking the driver's patches' samples.
         */
        LEARNED
    }

    private final Flags flags;
    private Stage stage = Stage.RENDER;
    private int frame = SceneLoader.DEFAULT_FRAME;
    private int requestedPatches;
    private int tracedPatches;
    private LassRun driverRun;
    private LoadedScene driverScene;

    private BucketRender(Flags flags) {
        this.flags = flags;
    }

    /** Parses {@code SCENE [render flags]}; bad flags are a {@link UsageException} naming the flag. */
    public static BucketRender parse(List<String> args) {
        BucketRender render = new BucketRender(parseRaw(args));
        render.check();
        return render;
    }

    /**
     * The flags of a task: as given to the driver, with the scene and the model read from the
     * task's own copies and the given number of render threads; no image file.
     */
    public static BucketRender forTask(List<String> args, Path sceneFile, Path modelFile, int threads) {
        return forTask(args, sceneFile, modelFile, threads, Stage.RENDER, 0, SceneLoader.DEFAULT_FRAME, 0, 0);
    }

    /**
     * A task of one {@link Stage}; for {@link Stage#LEARNED}, {@code modelFile} is the model the
     * driver learned and {@code cutoff} its cutoff (a null model: Sunflow's rule), and the first
     * {@code tracedPatches} of {@code requestedPatches} patches are the driver's.
     */
    public static BucketRender forTask(List<String> args, Path sceneFile, Path modelFile, int threads, Stage stage,
                                       double cutoff, int frame, int requestedPatches, int tracedPatches) {
        Flags flags = parseRaw(args);
        flags.render.anim = null;
        flags.render.scene = sceneFile;
        flags.render.output = null;
        flags.render.threads = threads;
        if (stage == Stage.LEARNED) {
            LassFlags l = flags.lass;
            l.mode.learn = false;
            l.learnShare = null;
            l.saveModel = null;
            l.target = null;
            l.match = false;
            l.mode.adaptive = modelFile;
            l.cutoff = modelFile == null ? null : cutoff;
            if (modelFile == null) {
                l.mode.policy = org.lass.sampling.Policies.CONTRAST;
                l.threshold = null;
            }
        } else if (flags.lass.mode.adaptive != null) {
            flags.lass.mode.adaptive = modelFile;
        }
        BucketRender render = new BucketRender(flags);
        render.stage = stage;
        render.frame = frame;
        render.requestedPatches = requestedPatches;
        render.tracedPatches = tracedPatches;
        render.check();
        return render;
    }

    private static Flags parseRaw(List<String> args) {
        Flags flags = new Flags();
        CommandLine commandLine = new CommandLine(flags);
        commandLine.setPosixClusteredShortOptionsAllowed(false);
        try {
            commandLine.parseArgs(args.toArray(String[]::new));
        } catch (CommandLine.ParameterException e) {
            throw new UsageException(e.getMessage());
        }
        return flags;
    }

    private void check() {
        RenderFlags r = flags.render;
        LassFlags l = flags.lass;
        if (l.mode.train != null || l.heatmap != null || l.reference != null || l.preview || r.buildOnly || r.ipr
            || r.showAntiAliasing) {
            throw new UsageException("lass spark does not take " + UNSUPPORTED + " (render locally for those)");
        }
        if (r.anim != null && stage == Stage.RENDER) {
            int start = r.anim[r.anim.length - 2];
            int end = r.anim[r.anim.length - 1];
            if (start > end || start < 0 || (long) end - start >= RenderCommand.MAX_FRAMES) {
                throw new UsageException("-anim " + start + " " + end + ": give 0 <= START <= END, at most "
                    + RenderCommand.MAX_FRAMES + " frames");
            }
            if (l.mode.learn) {
                throw new UsageException("lass spark does not take --learn with -anim yet: learn on one frame with"
                    + " --save-model, then lass spark -anim ... --adaptive MODEL");
            }
            if (r.output != null && start < end && !r.output.getFileName().toString().contains("#")) {
                throw new UsageException("-anim writes one image per frame: put a # for the frame number in -o's file"
                    + " name, e.g. -o frame.#.png");
            }
        }
        if (r.sampler != null && !r.sampler.equals(LassSampler.NAME) && !r.sampler.equals("bucket")) {
            throw new UsageException("lass spark renders with lass's bucket sampler, not -sampler " + r.sampler);
        }
        r.sampler = null;
        if (!l.usesLassSampler()) {
            l.mode.policy = org.lass.sampling.Policies.CONTRAST;
        }
        new LassRun(l).validate(r);
    }

    /** The scene file given. */
    public Path scene() {
        return flags.render.scene;
    }

    /** The model file of {@code --adaptive}, or null. */
    public Path model() {
        return flags.lass.mode.adaptive;
    }

    /** The image file of {@code -o}, or null. */
    public Path output() {
        return flags.render.output;
    }

    /** The frames to render: {@code -anim}'s range, or Sunflow's default frame. */
    public int[] frames() {
        int[] a = flags.render.anim;
        if (a == null) {
            return new int[] {SceneLoader.DEFAULT_FRAME};
        }
        return java.util.stream.IntStream.rangeClosed(a[a.length - 2], a[a.length - 1]).toArray();
    }

    /** Whether {@code -anim} was given. */
    public boolean animation() {
        return flags.render.anim != null;
    }

    /** The image file of one frame: {@code -o} with {@code -anim}'s # replaced by the frame number. */
    public Path output(int frameNumber) {
        return flags.render.anim == null ? flags.render.output : RenderCommand.framePath(flags.render.output, frameNumber);
    }

    /** Sunflow's log verbosity asked for ({@code -v}). */
    public int verbosity() {
        return flags.render.verbosity;
    }

    /** Whether {@code -progress} was given. */
    public boolean progress() {
        return flags.render.progress;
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
        LoadedScene scene = SceneLoader.load(flags.render.scene, frameNumber);
        scene.apply(flags.render.toRenderOptions().validate());
        String sceneSampler = scene.settings().sampler();
        if (!sceneSampler.equals("bucket") && !sceneSampler.equals(LassSampler.NAME)) {
            throw new UsageException("scene " + flags.render.scene + " asks for Sunflow's '" + sceneSampler + "' sampler;"
                + " lass spark renders with lass's bucket sampler (give -sampler bucket to render it that way)");
        }
        LassRun lass = new LassRun(flags.lass);
        lass.validate(flags.render);
        boolean keep = false;
        try {
            RenderOptions options = lass.prepare(scene, err);
            scene.apply(options);
            SceneSettings s = scene.settings();
            String policy = lass.session().policyName();
            if (flags.lass.mode.learn) {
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

    /** Whether this is a {@code --learn} render (two stages). */
    public boolean learning() {
        return flags.lass.mode.learn;
    }

    /**
     * What the driver's learning produced.
     *
     * @param cutoff the cutoff the buckets refine at (ignored when {@code rule})
     * @param description the classifier and its options, or why the rule renders
     * @param requestedPatches the patches the learning asked for
     * @param tracedPatches the patches it traced (their first ones), which the tasks trace again
     * @param rule whether the buckets render with Sunflow's rule (learning fell back)
     * @param seconds the driver's learning time, patches included
     */
    public record Learned(double cutoff, String description, int requestedPatches, int tracedPatches, boolean rule,
                          double seconds) {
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
        String description = "Sunflow's contrast rule (learning would not pay for itself)";
        if (model != null) {
            try {
                model.save(modelFile);
            } catch (IOException e) {
                throw new UncheckedIOException("cannot write the learned model: " + e.getMessage(), e);
            }
            description = model.info().provenance().classifierText()
                + (rule ? ", not cheaper than Sunflow's rule at its quality: the rule renders" : "");
        }
        return new Learned(driverRun.cutoff(), description, driverRun.learnPatches(), traced, rule, seconds);
    }

    /** {@code --save-model}'s file, or null. */
    public Path saveModelTarget() {
        return flags.lass.saveModel;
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
     */
    public record Rendered(RenderStats stats, RenderCounters counters) {
    }

    /**
     * Renders the buckets marked in {@code mask} into {@code display} (a task's flags, see
     * {@link #forTask}). Several calls may run at once in one JVM.
     */
    public Rendered render(int bucketsX, int bucketsY, boolean[] mask, Display display) {
        SunflowLog.install();
        LassSampler.register();
        LassRun lass = new LassRun(flags.lass);
        lass.validate(flags.render);
        try {
            LoadedScene scene = SceneLoader.load(flags.render.scene, frame);
            scene.apply(flags.render.toRenderOptions().validate());
            scene.apply(lass.prepare(scene, System.err));
            RenderSession session = lass.session();
            session.onlyBuckets(bucketsX, bucketsY, mask);
            if (stage == Stage.LEARNED && tracedPatches > 0) {
                session.reusePatches(requestedPatches, tracedPatches);
            }
            RenderStats stats = Renderer.render(scene, display);
            return new Rendered(stats, session.counters());
        } catch (IOException e) {
            throw new UncheckedIOException(e.getMessage(), e);
        } finally {
            lass.abort();
        }
    }

    /** The policy as the summary shows it: the policy name, or the model file. */
    public String describe() {
        return flags.lass.mode.learn ? "learned in the render" : flags.lass.mode.adaptive != null ? "learned ("
            + flags.lass.mode.adaptive + ")" : String.valueOf(flags.lass.mode.policy);
    }
}
