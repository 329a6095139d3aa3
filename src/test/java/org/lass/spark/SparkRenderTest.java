package org.lass.spark;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.render.RenderResult;
import org.lass.render.SparkResult;
import org.lass.render.SummaryText;
import org.lass.cli.CliRun;
import org.lass.testkit.ProjectDir;

/**
 * {@code lass spark} on a real Spark in local mode: the image equals a local render byte for byte
 * (Sunflow's own sampler, lass's contrast, full and adaptive policies, filter borders across
 * buckets), on a scene with an include and a texture whose folder is shipped with the job; bad
 * input ends with one line, a non-zero exit and no image.
 */
class SparkRenderTest {
    static final Path PROJECT = ProjectDir.path();
    static final String SCENE = PROJECT.resolve("scenes/include_textured.sc").toString();
    static final String MODEL = PROJECT.resolve("models/textured_plane-j48-t0.1.model").toString();
    /** 80x60 in buckets of 16: 5x4 buckets, a wide filter so that every bucket border matters. */
    static final String[] SMALL = {"-resolution", "80", "60", "-bucket", "16", "hilbert", "-v", "0"};

    @TempDir
    Path folder;

    static CliRun lass(String... args) {
        return CliRun.of(args);
    }

    static String[] args(String command, String scene, Path output, String[] flags, String... more) {
        List<String> all = new ArrayList<>(List.of(command, scene));
        all.addAll(List.of(SMALL));
        all.addAll(List.of(flags));
        all.addAll(List.of(more));
        all.add("-o");
        all.add(output.toString());
        return all.toArray(String[]::new);
    }

    private void assertSameImage(String[] renderFlags, String[] sparkFlags, String name) throws Exception {
        Path local = folder.resolve(name + "-local.png");
        Path spark = folder.resolve(name + "-spark.png");
        CliRun r = lass(args("render", SCENE, local, renderFlags));
        assertEquals(0, r.code(), r.err());
        CliRun s = lass(args("spark", SCENE, spark, sparkFlags, "--master", "local[2]"));
        assertEquals(0, s.code(), s.err());
        assertArrayEquals(Files.readAllBytes(local), Files.readAllBytes(spark), name + ": spark image differs");
        assertSparkResult(s, r.result(), spark);
    }

    /**
     * The typed result of a one-frame spark run {@code s} that wrote {@code image}: the image's figures
     * those of the local render {@code local} (same rays), what Spark did, and its summary the lines a
     * user reads.
     */
    static void assertSparkResult(CliRun s, RenderResult local, Path image) {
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
        String scene = PROJECT.resolve("scenes/gumbo_teapot.sc").toString();
        String model = PROJECT.resolve("models/gumbo_teapot-j48-t0.1.model").toString();
        List<String> size = List.of("-resolution", "160", "90", "-aa", "0", "2", "-v", "0");
        List<String> learned = List.of("--quality", "40");
        List<String> matched = List.of("--adaptive", model, "--quality", "40");
        for (List<String> flags : List.of(learned, matched)) {
            String name = flags == learned ? "learned" : "matched";
            Path local = folder.resolve("quality-local-" + name + ".png");
            Path spark = folder.resolve("quality-spark-" + name + ".png");
            List<String> render = new ArrayList<>(List.of("render", scene));
            render.addAll(size);
            render.addAll(flags);
            render.addAll(List.of("-threads", "2", "-o", local.toString()));
            CliRun r = lass(render.toArray(String[]::new));
            assertEquals(0, r.code(), r.err());
            List<String> sparkArgs = new ArrayList<>(List.of("spark", scene));
            sparkArgs.addAll(size);
            sparkArgs.addAll(flags);
            sparkArgs.addAll(List.of("--master", "local[2]", "--tiles", "3", "-o", spark.toString()));
            CliRun s = lass(sparkArgs.toArray(String[]::new));
            assertEquals(0, s.code(), s.err());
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
        String[] flags = {"-filter", "mitchell", "-aa", "0", "2"};
        assertSameImage(flags, flags, "contrast");
    }

    @Test
    void fullDepthEqualsLocalWithTilesThatSplitRows() throws Exception {
        String[] flags = {"--policy", "full", "-aa", "0", "1", "-filter", "lanczos"};
        String[] spark = Stream.concat(Stream.of(flags), Stream.of("--tiles", "7")).toArray(String[]::new);
        assertSameImage(flags, spark, "full");
    }

    @Test
    void adaptiveWithAShippedModelEqualsLocal() throws Exception {
        String[] flags = {"--adaptive", MODEL, "-filter", "gaussian"};
        assertSameImage(flags, flags, "adaptive");
    }

    @Test
    void learnOnTheDriverThenBucketsEqualsLocalLearn() throws Exception {
        // A fifth of the pixels in full-depth patches: the driver learns and matches the cutoff as the local render
        // does (no --cutoff needed), then every bucket is a task that traces the driver's patches in it again.
        String[] matched = {"--learn", "--learn-share", "0.2", "-aa", "0", "2", "-filter", "gaussian"};
        String[] fixed = {"--learn", "--learn-share", "0.2", "--cutoff", "0.3", "-aa", "0", "2", "-filter", "gaussian"};
        // The default share: on an image this small the probe sends every bucket to the rule, on the driver too.
        String[] probed = {"--learn", "-aa", "0", "2", "-filter", "gaussian"};
        for (String[] flags : List.of(matched, fixed, probed)) {
            String name = flags == fixed ? "fixed" : flags == probed ? "probed" : "matched";
            Path local = folder.resolve("learn-local-" + name + ".png");
            Path spark = folder.resolve("learn-spark-" + name + ".png");
            Path saved = folder.resolve("learned-" + name + ".model");
            CliRun r = lass(args("render", SCENE, local, flags));
            assertEquals(0, r.code(), r.err());
            CliRun s = lass(args("spark", SCENE, spark, flags, "--master", "local[2]", "--save-model", saved.toString()));
            assertEquals(0, s.code(), s.err());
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
        String scene = PROJECT.resolve("scenes/gumbo_teapot.sc").toString();
        String model = PROJECT.resolve("models/gumbo_teapot-j48-t0.1.model").toString();
        String[] flags = {"-anim", "1", "2", "-resolution", "128", "72", "-aa", "0", "2", "--adaptive", model,
            "--quality", "38", "-v", "0"};
        List<String> render = new ArrayList<>(List.of("render", scene));
        render.addAll(List.of(flags));
        render.addAll(List.of("-threads", "2", "-o", folder.resolve("qlocal.#.png").toString()));
        CliRun r = lass(render.toArray(String[]::new));
        assertEquals(0, r.code(), r.err());
        List<String> spark = new ArrayList<>(List.of("spark", scene));
        spark.addAll(List.of(flags));
        spark.addAll(List.of("--master", "local[2]", "-o", folder.resolve("qspark.#.png").toString()));
        CliRun s = lass(spark.toArray(String[]::new));
        assertEquals(0, s.code(), s.err());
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
        CliRun learned = lass("spark", scene, "-anim", "1", "2", "--quality", "38", "-v", "0", "-o",
            folder.resolve("never.#.png").toString());
        assertEquals(2, learned.code(), learned.err());
        assertTrue(learned.errorLine().contains("does not take --quality without --adaptive MODEL with -anim yet"),
            learned.err());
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
        CliRun r = lass("render", script.toString(), "-anim", "1", "3", "-filter", "mitchell", "-v", "0", "-o",
            folder.resolve("local.#.png").toString());
        assertEquals(0, r.code(), r.err());
        CliRun s = lass("spark", script.toString(), "-anim", "1", "3", "-filter", "mitchell", "-v", "0", "--master",
            "local[2]", "-o", folder.resolve("spark.#.png").toString());
        assertEquals(0, s.code(), s.err());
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
        CliRun s = lass("spark", script.toString(), "--master", "local[1]", "-o", out.toString());
        assertEquals(1, s.code(), s.err());
        assertTrue(s.err().contains("executor_only.java failed in build() at line 11"), s.err());
        assertTrue(s.err().contains("no lamp on this executor"), s.err());
        assertEquals(1, s.err().lines().filter(l -> l.startsWith("lass: error:")).count(), s.err());
        assertFalse(s.err().contains("\tat "), s.err());
        assertFalse(Files.exists(out));
        assertNoTemporaryImages();
    }

    @Test
    void badInputEndsWithOneLineAndNoImage() throws Exception {
        Path out = folder.resolve("never.png");
        CliRun badMaster = lass("spark", SCENE, "--master", "nowhere://x", "-v", "0", "-o", out.toString());
        assertEquals(2, badMaster.code(), badMaster.err());
        assertTrue(badMaster.err().contains("unknown Spark master URL 'nowhere://x'"), badMaster.err());

        int port;
        try (java.net.ServerSocket socket = new java.net.ServerSocket(0)) {
            port = socket.getLocalPort();
        }
        CliRun noExecutor = lass("spark", SCENE, "--master", "spark://127.0.0.1:" + port, "--executor-timeout", "3",
            "--conf", "spark.driver.host=127.0.0.1", "-v", "0", "-o", out.toString());
        assertEquals(1, noExecutor.code(), noExecutor.err());
        assertTrue(noExecutor.err().contains("no Spark master at spark://127.0.0.1:" + port + " registered the job"
            + " within 3 s"), noExecutor.err());

        CliRun noOutput = lass("spark", SCENE, "--master", "local[1]");
        assertEquals(2, noOutput.code(), noOutput.err());
        assertTrue(noOutput.err().contains("needs -o FILE"), noOutput.err());

        CliRun missing = lass("spark", folder.resolve("missing.sc").toString(), "--master", "local[1]", "-o", out.toString());
        assertEquals(1, missing.code(), missing.err());
        assertTrue(missing.err().contains("scene file not found"), missing.err());

        CliRun unsupported = lass("spark", SCENE, "--heatmap", folder.resolve("h.png").toString(), "-o", out.toString());
        assertEquals(2, unsupported.code(), unsupported.err());
        for (CliRun r : List.of(badMaster, noExecutor, noOutput, missing, unsupported)) {
            assertEquals(1, r.err().lines().filter(l -> l.startsWith("lass: error:")).count(), r.err());
            assertFalse(r.err().contains("\tat "), r.err());
        }
        assertFalse(Files.exists(out));
        assertNoTemporaryImages();
    }

    private void assertNoTemporaryImages() throws Exception {
        try (Stream<Path> files = Files.list(folder)) {
            assertEquals(List.of(), files.filter(p -> p.getFileName().toString().contains(".tmp")).toList());
        }
    }
}
