package org.lass.spark;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.render.ImageSettings;
import org.lass.render.Outputs;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.render.RenderResult;
import org.lass.render.SparkResult;
import org.lass.render.SummaryText;
import org.lass.render.UsageException;
import org.lass.sampling.Policies;
import org.lass.testkit.Failure;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.testkit.ProjectDir;

/**
 * {@code lass spark} on a real Spark in local mode: the image equals a local render byte for byte
 * (Sunflow's own sampler, lass's contrast, full and adaptive policies, filter borders across
 * buckets), on a scene with an include and a texture whose folder is shipped with the job. Typed
 * jobs, run locally ({@link JobRun}) and on Spark ({@link SparkRuns}); and, through the command
 * line's fixture, bad input ends with one line, a non-zero exit and no image.
 */
class SparkRenderTest {
    static final Path PROJECT = ProjectDir.path();
    static final Path SCENE = PROJECT.resolve("scenes/include_textured.sc");
    static final Path MODEL = PROJECT.resolve("models/textured_plane-j48-t0.1.model");
    /** 80x60 in buckets of 16: 5x4 buckets, a wide filter so that every bucket border matters. */
    static final ImageSettings SMALL = Jobs.quiet().withResolution(80, 60).withBucket(16, "hilbert");

    @TempDir
    Path folder;

    /** {@code scene} at {@code image}'s settings with {@code policy}, writing {@code output}. */
    static RenderJob job(Path scene, ImageSettings image, PolicyChoice policy, Path output) {
        return RenderJob.of(scene).withImage(image).withPolicy(policy).withOutputs(Jobs.writing(output));
    }

    /** The same image on Spark ({@code local[2]}, {@code tiles} tasks or the default) and locally. */
    private void assertSameImage(ImageSettings image, PolicyChoice policy, Integer tiles, String name) throws Exception {
        Path local = folder.resolve(name + "-local.png");
        Path spark = folder.resolve(name + "-spark.png");
        JobRun r = JobRun.of(job(SCENE, image, policy, local));
        JobRun s = SparkRuns.run(job(SCENE, image, policy, spark), "local[2]", tiles);
        assertArrayEquals(Files.readAllBytes(local), Files.readAllBytes(spark), name + ": spark image differs");
        assertSparkResult(s, r.result(), spark);
    }

    /**
     * The typed result of a one-frame spark run {@code s} that wrote {@code image}: the image's figures
     * those of the local render {@code local} (same rays), what Spark did, and its summary the lines a
     * user reads.
     */
    static void assertSparkResult(JobRun s, RenderResult local, Path image) {
        RenderResult result = s.result();
        SparkResult spark = s.spark();
        assertEquals(1, s.results().size(), s.out());
        assertEquals("local[2]", spark.master(), s.out());
        assertEquals(List.of("driver"), spark.executors().stream().map(SparkResult.Executor::id).toList(), s.out());
        assertTrue(spark.tasks().count() >= 1 && spark.tasks().count() <= spark.tasks().buckets(), s.out());
        assertEquals(spark.tasks().bucketsX() * spark.tasks().bucketsY(), spark.tasks().buckets(), s.out());
        assertTrue(spark.stages().render() > 0 && spark.stages().taskRendering() > 0, s.out());
        assertEquals(0, spark.failedAttempts(), s.out());
        assertEquals(List.of(local.width(), local.height(), local.aaMin(), local.aaMax()),
            List.of(result.width(), result.height(), result.aaMin(), result.aaMax()), s.out());
        assertEquals(local.filter(), result.filter(), s.out());
        assertEquals(local.samples().eyeRays(), result.samples().eyeRays(), s.out());
        assertEquals(local.samples().totalRays(), result.samples().totalRays(), s.out());
        assertEquals(image.toString(), result.files().image(), s.out());
        // The summary printed is the one formatter's text of the result (its lines, in order: SummaryTextTest).
        assertEquals(SummaryText.of(result).format(), s.out());
    }

    @Test
    void aQualityTargetRendersAStagePerWaveAndEqualsLocal() throws Exception {
        // The driver learns (or matches the given model), then each wave is a stage whose policy the driver's wave
        // control sets from the probes the tasks of the waves before it sent back: the bytes, the estimate and the
        // waves' settings are the local render's.
        Path scene = PROJECT.resolve("scenes/gumbo_teapot.sc");
        Path model = PROJECT.resolve("models/gumbo_teapot-j48-t0.1.model");
        ImageSettings size = Jobs.image(160, 90, 0, 2);
        PolicyChoice learned = new PolicyChoice.Stock().withQuality(40.0);
        PolicyChoice matched = new PolicyChoice.Learned(model, null, null).withQuality(40.0);
        for (PolicyChoice policy : List.of(learned, matched)) {
            String name = policy == learned ? "learned" : "matched";
            Path local = folder.resolve("quality-local-" + name + ".png");
            Path spark = folder.resolve("quality-spark-" + name + ".png");
            JobRun r = JobRun.of(job(scene, size.withThreads(2), policy, local));
            JobRun s = SparkRuns.run(job(scene, size, policy, spark), "local[2]", 3);
            assertArrayEquals(Files.readAllBytes(local), Files.readAllBytes(spark), name + ": spark --quality image differs");
            assertSparkResult(s, r.result(), spark);
            RenderResult.Quality localQuality = r.session().learning().quality();
            SparkResult.DriverLearning learning = s.spark().learning();
            assertNotNull(localQuality, r.out());
            assertNotNull(learning, s.out());
            // The same choice, waves and estimate, to the last bit.
            assertEquals(localQuality, learning.quality(), s.out());
            assertEquals(r.session().learning().outcome(), learning.outcome(), s.out());
            // One stage per wave, each wave's setting as the local wave log names it, every bucket once.
            String[] logged = localQuality.waves().split("; ");
            assertEquals(logged.length, learning.waves().size(), s.out());
            for (int w = 0; w < logged.length; w++) {
                SparkResult.Wave wave = learning.waves().get(w);
                assertTrue(logged[w].startsWith("wave " + wave.wave() + ": " + wave.policy() + " ("), logged[w] + " / "
                    + wave);
                assertTrue(wave.tasks() >= 1 && wave.tasks() <= Math.min(3, wave.buckets()), wave.toString());
            }
            assertEquals(s.spark().tasks().buckets(), learning.waves().stream().mapToInt(SparkResult.Wave::buckets)
                .sum(), s.out());
            assertEquals(s.spark().tasks().count(), learning.tasks(), s.out());
            assertEquals(learning.waves().stream().mapToInt(SparkResult.Wave::tasks).sum(), learning.tasks(), s.out());
            assertTrue(learning.quality().drawn() > 0 && learning.quality().traced() > 0, s.out());
        }
    }

    @Test
    void contrastEqualsSunflowsOwnRender() throws Exception {
        // Plain render uses Sunflow's bucket sampler; spark uses lass's contrast policy, equal bit for bit.
        assertSameImage(SMALL.withFilter("mitchell").withAntiAliasing(0, 2), new PolicyChoice.Stock(), null, "contrast");
    }

    @Test
    void fullDepthEqualsLocalWithTilesThatSplitRows() throws Exception {
        assertSameImage(SMALL.withAntiAliasing(0, 1).withFilter("lanczos"), Jobs.policy(Policies.FULL), 7, "full");
    }

    @Test
    void adaptiveWithAShippedModelEqualsLocal() throws Exception {
        assertSameImage(SMALL.withFilter("gaussian"), new PolicyChoice.Learned(MODEL, null, null), null, "adaptive");
    }

    @Test
    void learnOnTheDriverThenBucketsEqualsLocalLearn() throws Exception {
        // A fifth of the pixels in full-depth patches: the driver learns and matches the cutoff as the local render
        // does (no --cutoff needed), then every bucket is a task that traces the driver's patches in it again.
        ImageSettings image = SMALL.withAntiAliasing(0, 2).withFilter("gaussian");
        PolicyChoice matched = new PolicyChoice.Learn(null, 0.2, null);
        PolicyChoice fixed = new PolicyChoice.Learn(0.3, 0.2, null);
        // The default share: on an image this small the probe sends every bucket to the rule, on the driver too.
        PolicyChoice probed = new PolicyChoice.Learn(null, null, null);
        for (PolicyChoice flags : List.of(matched, fixed, probed)) {
            String name = flags == fixed ? "fixed" : flags == probed ? "probed" : "matched";
            Path local = folder.resolve("learn-local-" + name + ".png");
            Path spark = folder.resolve("learn-spark-" + name + ".png");
            Path saved = folder.resolve("learned-" + name + ".model");
            JobRun r = JobRun.of(job(SCENE, image, flags, local));
            JobRun s = SparkRuns.run(job(SCENE, image, flags, spark).withOutputs(new Outputs(spark, null, null, saved,
                null)), "local[2]");
            assertArrayEquals(Files.readAllBytes(local), Files.readAllBytes(spark), name + ": spark --learn image differs");
            assertSparkResult(s, r.result(), spark);
            SparkResult.DriverLearning learning = s.spark().learning();
            assertNotNull(learning, s.out());
            // The driver learned as the local render did: the same outcome, patches and cutoff.
            RenderResult.Learning localLearning = r.session().learning();
            assertEquals(localLearning.outcome(), learning.outcome(), s.out());
            assertEquals(localLearning.patches().count(), learning.patches(), s.out());
            if (learning.outcome() == RenderResult.Outcome.LEARNED) {
                assertEquals(r.session().cutoff(), learning.cutoff(), s.out());
            }
            assertEquals(learning.buckets(), s.spark().tasks().buckets(), s.out());
            assertEquals(flags == matched, localLearning.match() != null, r.out());
            assertEquals(flags == probed, learning.outcome() == RenderResult.Outcome.RULE_BY_PROBE, s.out());
            // Sent to the rule before training: no classifier on the driver.
            assertEquals(flags == probed, learning.classifier() == null, s.out());
            // A model is saved unless the probe sent the render to the rule before training.
            assertEquals(flags != probed, Files.isRegularFile(saved), name + "\n" + s.out());
            if (flags != probed) {
                assertTrue(Files.size(saved) > 100, name);
            }
        }
    }

    @Test
    void eachFrameOfAnAnimationToAQualityReAimsAsLocally() throws Exception {
        // -anim with --adaptive MODEL --quality: every frame matches the model on its own patches and renders in
        // waves, on the driver and in stages, as each local frame does.
        Path scene = PROJECT.resolve("scenes/gumbo_teapot.sc");
        Path model = PROJECT.resolve("models/gumbo_teapot-j48-t0.1.model");
        ImageSettings size = Jobs.image(128, 72, 0, 2);
        RenderJob frames = RenderJob.of(scene).withFrames(new RenderJob.Frames(1, 2))
            .withPolicy(new PolicyChoice.Learned(model, null, null).withQuality(38.0));
        JobRun r = JobRun.of(frames.withImage(size.withThreads(2)).withOutputs(Jobs.writing(folder.resolve("qlocal.#.png"))));
        JobRun s = SparkRuns.run(frames.withImage(size).withOutputs(Jobs.writing(folder.resolve("qspark.#.png"))),
            "local[2]");
        assertEquals(2, s.results().size(), s.out());
        for (int frame = 1; frame <= 2; frame++) {
            String n = String.format("%04d", frame);
            assertArrayEquals(Files.readAllBytes(folder.resolve("qlocal." + n + ".png")),
                Files.readAllBytes(folder.resolve("qspark." + n + ".png")), "frame " + frame + " differs");
            RenderResult.Quality local = r.results().get(frame - 1).lass().learning().quality();
            SparkResult.DriverLearning learning = s.results().get(frame - 1).spark().learning();
            assertNotNull(local, r.out());
            assertEquals(local, learning.quality(), s.out());
            assertFalse(learning.waves().isEmpty(), s.out());
        }
        // A --learn render to a quality learns on its first frame only, locally: not on Spark yet, in one line.
        RenderJob learned = RenderJob.of(scene).withFrames(new RenderJob.Frames(1, 2)).withImage(Jobs.quiet())
            .withPolicy(new PolicyChoice.Stock().withQuality(38.0)).withOutputs(Jobs.writing(folder.resolve("never.#.png")));
        UsageException refused = assertThrows(UsageException.class, () -> SparkRuns.run(learned, "local[2]"));
        assertTrue(refused.getMessage().contains("does not take --quality without --adaptive MODEL with -anim yet"),
            refused.getMessage());
        assertFalse(Files.exists(folder.resolve("never.0001.png")));
    }

    @Test
    void framesOfAnAnimationEqualLocalFrames() throws Exception {
        Path script = folder.resolve("moving.java");
        Files.writeString(script, String.join("\n",
            "public void build() {",
            "    parameter(\"resolutionX\", 48);",
            "    parameter(\"resolutionY\", 32);",
            "    parameter(\"aa.min\", 0);",
            "    parameter(\"aa.max\", 1);",
            "    parameter(\"bucket.size\", 16);",
            "    options(DEFAULT_OPTIONS);",
            "    parameter(\"transform\", Matrix4.lookAt(new Point3(0, -6, 1), new Point3(0, 0, 0), new Vector3(0, 0, 1)));",
            "    parameter(\"fov\", 40f);",
            "    parameter(\"aspect\", 1.5f);",
            "    camera(\"camera\", \"pinhole\");",
            "    parameter(\"camera\", \"camera\");",
            "    options(DEFAULT_OPTIONS);",
            "    parameter(\"center\", new Point3(2, -4, 4));",
            "    parameter(\"power\", null, 300f, 300f, 300f);",
            "    light(\"lamp\", \"point\");",
            "    parameter(\"diffuse\", null, 0.8f, 0.3f, 0.2f);",
            "    shader(\"red\", \"diffuse\");",
            "    geometry(\"ball\", \"sphere\");",
            "    parameter(\"shaders\", \"red\");",
            "    parameter(\"transform\", Matrix4.translation(-1.5f + 0.75f * currentFrame(), 0, 0));",
            "    instance(\"ball.instance\", \"ball\");",
            "}", ""));
        RenderJob frames = RenderJob.of(script).withFrames(new RenderJob.Frames(1, 3))
            .withImage(Jobs.quiet().withFilter("mitchell"));
        JobRun.of(frames.withOutputs(Jobs.writing(folder.resolve("local.#.png"))));
        JobRun s = SparkRuns.run(frames.withOutputs(Jobs.writing(folder.resolve("spark.#.png"))), "local[2]");
        for (int frame = 1; frame <= 3; frame++) {
            String n = String.format("%04d", frame);
            assertArrayEquals(Files.readAllBytes(folder.resolve("local." + n + ".png")),
                Files.readAllBytes(folder.resolve("spark." + n + ".png")), "frame " + frame + " differs");
        }
        assertFalse(Arrays.equals(Files.readAllBytes(folder.resolve("spark.0001.png")),
            Files.readAllBytes(folder.resolve("spark.0003.png"))), "the frames should differ");
        assertEquals(List.of(1, 2, 3), s.results().stream().map(f -> f.frame().frame()).toList(), s.out());
        for (RenderResult f : s.results()) {
            assertEquals(List.of(1, 3), List.of(f.frame().first(), f.frame().last()), s.out());
            assertEquals(folder.resolve(String.format("spark.%04d.png", f.frame().frame())).toString(), f.files().image());
        }
        // Only the first frame pays for Spark's start-up.
        assertTrue(s.results().get(0).spark().stages().sparkStartup() > 0, s.out());
        assertEquals(0, s.results().get(2).spark().stages().sparkStartup(), s.out());
        // Each frame's summary is printed, as the formatter writes it from that frame's result.
        for (RenderResult f : s.results()) {
            assertTrue(s.out().contains(SummaryText.of(f).format()), s.out());
        }
    }

    /*
     * Bad Spark input, typed: each is refused with the exception the command line reports as one line
     * with its exit code (testkit.Failure; that mapping is cli.MainTest's), and no image. They stay
     * in this class: the no-master case leaves a SparkContext starting in the background that Spark
     * stops about a minute later, and that stop clears Spark's process-wide SparkEnv under whatever
     * Spark job runs then (seen: SparkFaultsTest failing with a NullPointerException from
     * SparkEnv.get() when these ran a minute before it).
     */
    @Test
    void aSceneErrorOnTheExecutorsIsOneLine() throws Exception {
        // Builds on the driver, throws in the executors' tasks: a scene error that only a task can hit.
        Path script = folder.resolve("executor_only.java");
        Files.writeString(script, String.join("\n",
            "public void build() {",
            "    parameter(\"resolutionX\", 32);",
            "    parameter(\"resolutionY\", 24);",
            "    options(DEFAULT_OPTIONS);",
            "    parameter(\"transform\", Matrix4.lookAt(new Point3(0, -5, 1), new Point3(0, 0, 0), new Vector3(0, 0, 1)));",
            "    parameter(\"fov\", 45f);",
            "    camera(\"camera\", \"pinhole\");",
            "    parameter(\"camera\", \"camera\");",
            "    options(DEFAULT_OPTIONS);",
            "    if (org.apache.spark.TaskContext.get() != null) {",
            "        throw new IllegalStateException(\"no lamp on this executor\");",
            "    }",
            "}", ""));
        Path out = folder.resolve("never.png");
        SparkRuns.failure(RenderJob.of(script).withOutputs(Jobs.writing(out)), SparkRuns.Settings.on("local[1]"))
            .expect(Failure.Kind.FAILURE, "executor_only.java failed in build() at line 11", "no lamp on this executor");
        assertFalse(Files.exists(out));
        assertNoTemporaryImages();
    }

    @Test
    void badInputEndsWithOneLineAndNoImage() throws Exception {
        Path out = folder.resolve("never.png");
        RenderJob job = RenderJob.of(SCENE).withImage(Jobs.quiet()).withOutputs(Jobs.writing(out));
        SparkRuns.failure(job, SparkRuns.Settings.on("nowhere://x"))
            .expect(Failure.Kind.USAGE, "unknown Spark master URL 'nowhere://x'");

        int port;
        try (java.net.ServerSocket socket = new java.net.ServerSocket(0)) {
            port = socket.getLocalPort();
        }
        SparkRuns.failure(job, SparkRuns.Settings.on("spark://127.0.0.1:" + port).withExecutorTimeout(3)
            .withConf("spark.driver.host=127.0.0.1")).expect(Failure.Kind.FAILURE, "no Spark master at spark://127.0.0.1:"
                + port + " registered the job within 3 s");

        SparkRuns.failure(job.withOutputs(Outputs.NONE), SparkRuns.Settings.on("local[1]"))
            .expect(Failure.Kind.USAGE, "needs -o FILE");
        SparkRuns.failure(job.withScene(folder.resolve("missing.sc")), SparkRuns.Settings.on("local[1]"))
            .expect(Failure.Kind.FAILURE, "scene file not found");
        SparkRuns.failure(job.withOutputs(Jobs.writing(out).withHeatmap(folder.resolve("h.png"))),
            SparkRuns.Settings.on(null)).expect(Failure.Kind.USAGE);
        assertFalse(Files.exists(out));
        assertNoTemporaryImages();
    }

    private void assertNoTemporaryImages() throws Exception {
        try (java.util.stream.Stream<Path> files = Files.list(folder)) {
            assertEquals(List.of(), files.filter(p -> p.getFileName().toString().contains(".tmp")).toList());
        }
    }
}
