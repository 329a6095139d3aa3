package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.lass.cli.Args.concat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.render.Io;
import org.lass.scene.QuickShader;
import org.lass.scene.RenderOptions;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.lass.io.JsonText;
import org.lass.render.Backend;
import org.lass.render.ImageSettings;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.render.RenderResult;
import org.lass.render.ResultJson;
import org.lass.render.SummaryText;
import org.lass.sampling.Policies;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.testkit.ProjectDir;

import picocli.CommandLine;

/**
 * The command line itself: flags parsed into a job that renders what the same typed job renders,
 * one-line errors with their exit codes, what {@code lass render} prints (the summary of its result,
 * or {@code --json}: one line a frame) and the help. The tests of rendering build typed jobs
 * ({@code testkit.JobRun}); this class and the bad-input checks beside it drive argv.
 */
class MainTest {
    static final Path PROJECT = ProjectDir.path();
    static final String EDGES = PROJECT.resolve("scenes/edges.sc").toString();
    static final Path MODEL = PROJECT.resolve("models/edges-j48-t0.1.model");
    static final String[] SMALL = {"-resolution", "96", "64", "-aa", "0", "2", "-filter", "gaussian", "-threads", "2",
        "-v", "0"};
    static final ImageSettings SMALL_IMAGE = Jobs.image(96, 64, 0, 2).withFilter("gaussian").withThreads(2);

    @TempDir
    Path folder;

    /** Exit code, standard output and standard error of one in-process run. */
    static CliRun run(String... args) {
        return CliRun.of(args);
    }

    static RenderFlags parse(String... args) {
        RenderCommand command = new RenderCommand(new Io(System.out, System.err));
        new CommandLine(command).parseArgs(args);
        return command.flags;
    }

    @Test
    void defaultsKeepTheScenesOwnSettings() {
        RenderFlags flags = parse("scene.sc");
        assertEquals(Path.of("scene.sc"), flags.scene);
        assertNull(flags.output);
        assertNull(flags.image.antiAliasing);
        assertNull(flags.image.resolution);
        assertNull(flags.image.threads);
        assertNull(flags.sampler);
        assertNull(flags.filter);
        assertNull(flags.contrast);
        assertNull(flags.samples);
        assertNull(flags.bucket);
        assertNull(flags.pathGiSamples);
        assertNull(flags.quickAmbientOcclusion);
        assertFalse(flags.ipr || flags.noGui || flags.highPriority || flags.lowPriority || flags.showAntiAliasing);
        assertFalse(flags.noGlobalIllumination || flags.noCaustics || flags.buildOnly || flags.progress);
        assertFalse(flags.quickGray || flags.quickNormals || flags.quickUvs || flags.quickId
                || flags.quickPrims || flags.quickWire);
        assertEquals(2, flags.image.verbosity);
        RenderOptions options = flags.toRenderOptions();
        assertNull(options.resolutionX());
        assertNull(options.aaMin());
        assertNull(options.sampler());
        assertNull(options.filter());
        assertNull(options.quickShader());
        assertTrue(options.extraParameters().isEmpty());
    }

    @Test
    void everyFlagIsParsed() {
        RenderFlags flags = parse("s.sc", "-o", "x.png", "-aa", "0", "0", "-aa", "-1", "2", "-resolution", "320", "240",
                "-threads", "3", "-sampler", "bucket", "-filter", "gaussian", "-contrast", "0.05", "-samples", "4",
                "-bucket", "16", "spiral", "-nogui", "-hipri", "-showaa", "-nogi", "-nocaustics", "-v", "3",
                "-quick_ambocc", "1.5", "-progress");
        RenderOptions options = flags.toRenderOptions().validate();
        assertEquals(Path.of("x.png"), flags.output);
        assertEquals(-1, options.aaMin());
        assertEquals(2, options.aaMax());
        assertEquals(320, options.resolutionX());
        assertEquals(240, options.resolutionY());
        assertEquals(3, options.threads());
        assertEquals("bucket", options.sampler());
        assertEquals("gaussian", options.filter());
        assertEquals(0.05f, options.contrast());
        assertEquals(4, options.samples());
        assertEquals(16, options.bucketSize());
        assertEquals("spiral", options.bucketOrder());
        assertTrue(flags.noGui);
        assertTrue(options.noGlobalIllumination());
        assertTrue(options.noCaustics());
        assertEquals(QuickShader.AMBIENT_OCCLUSION, options.quickShader());
        assertEquals(Boolean.FALSE, options.extraParameters().get("threads.lowPriority"));
        assertEquals(Boolean.TRUE, options.extraParameters().get("aa.display"));
        assertEquals(3, flags.image.verbosity);
        assertTrue(flags.progress);
    }

    @Test
    void eachQuickShaderAndIprMapToSunflowNames() {
        String[][] cases = {{"-quick_gray", "GRAY"}, {"-quick_normals", "NORMALS"}, {"-quick_uvs", "UVS"},
            {"-quick_id", "INSTANCE_ID"}, {"-quick_prims", "PRIMITIVE_ID"}, {"-quick_wire", "WIREFRAME"}};
        for (String[] c : cases) {
            assertEquals(QuickShader.valueOf(c[1]), parse("s.sc", c[0]).toRenderOptions().quickShader(), c[0]);
        }
        assertEquals("ipr", parse("s.sc", "-ipr").toRenderOptions().sampler());
        assertEquals("path", parse("s.sc", "-pathgi", "8").toRenderOptions().extraParameters().get("gi.engine"));
        assertEquals(Boolean.TRUE, parse("s.sc", "-lopri").toRenderOptions().extraParameters().get("threads.lowPriority"));
    }

    private static void assertOneLineError(CliRun run, int code, String... fragments) {
        assertEquals(code, run.code(), run.err());
        String[] lines = run.err().strip().split("\\R");
        assertEquals(1, lines.length, "one line: " + run.err());
        assertTrue(lines[0].startsWith("lass: error: "), lines[0]);
        for (String fragment : fragments) {
            assertTrue(lines[0].contains(fragment), "'" + fragment + "' in: " + lines[0]);
        }
        assertEquals("", run.out());
    }

    private void assertNoFilesIn(Path dir) throws IOException {
        try (Stream<Path> files = Files.list(dir)) {
            assertEquals(0, files.count(), "no output or temporary files left");
        }
    }

    @Test
    void unknownSamplerListsValidNames() throws IOException {
        assertOneLineError(run("render", EDGES, "-sampler", "magic", "-o", folder.resolve("a.png").toString()),
                2, "magic", "bucket", "ipr");
        assertNoFilesIn(folder);
    }

    @Test
    void unknownFilterListsValidNames() {
        assertOneLineError(run("render", EDGES, "-filter", "blurry"), 2, "blurry", "box", "gaussian", "mitchell");
    }

    @Test
    void impossibleResolutionsAreUsageErrors() {
        assertOneLineError(run("render", EDGES, "-resolution", "0", "24"), 2, "width");
        assertOneLineError(run("render", EDGES, "-resolution", "32", "-5"), 2, "height");
        assertOneLineError(run("render", EDGES, "-resolution", "20000", "24"), 2, "16384");
        assertOneLineError(run("render", EDGES, "-resolution", "32"), 2);
        assertOneLineError(run("render", EDGES, "-aa", "3", "1"), 2, "anti-aliasing");
    }

    /**
     * A flag exists once, with one rule: a bad value of a flag render shares with the preview or with
     * lass train is refused by each with render's one line, exit code 2, before any window or file.
     */
    @Test
    void aBadValueReadsTheSameFromEveryCommand() throws IOException {
        String model = folder.resolve("m.model").toString();
        String[][] withPreview = {
            {"--policy", "sharpest"},
            {"-resolution", "0", "24"},
            {"-resolution", "20000", "24"},
            {"-aa", "6", "6"},
            {"-aa", "2", "1"},
            {"-threads", "-1"},
            {"-v", "7"},
            {"--label", "median"},
            {"--threshold", "-0.1"},
            {"--threshold", "NaN"},
            {"--adaptive", model, "--cutoff", "-1"},
            {"--adaptive", model, "--cutoff", "Infinity"},
        };
        for (String[] flags : withPreview) {
            String render = withoutHelpPointer(run(concat(new String[] {"render", EDGES}, flags)).errorLine());
            CliRun preview = run(concat(new String[] {"preview", EDGES}, flags));
            assertEquals(2, preview.code(), String.join(" ", flags) + ": " + preview.err());
            assertEquals(render, withoutHelpPointer(preview.errorLine()), String.join(" ", flags));
        }
        String[][] withTrain = {
            {"--balance", "sideways"},
            {"--cutoff", "1.5"},
            {"--cutoff", "0"},
            {"--cutoff", "-1"},
            {"--seed", "many"},
        };
        for (String[] flags : withTrain) {
            String render = withoutHelpPointer(run(concat(new String[] {"render", EDGES, "--train", model}, flags))
                .errorLine());
            CliRun train = run(concat(new String[] {"train", folder.resolve("none.arff").toString(), "-o", model}, flags));
            assertEquals(2, train.code(), String.join(" ", flags) + ": " + train.err());
            assertEquals(render, withoutHelpPointer(train.errorLine()), String.join(" ", flags));
        }
        assertNoFilesIn(folder);
    }

    /** --match is an --adaptive option and sets the cutoff itself. */
    @Test
    void matchNeedsAModelAndNoCutoff() {
        String glass = PROJECT.resolve("scenes/glass.sc").toString();
        assertOneLineError(run(concat(new String[] {"render", glass, "--match"}, SMALL)), 2, "--match needs --adaptive");
        assertOneLineError(run(concat(new String[] {"render", glass, "--adaptive", MODEL.toString(), "--match", "--cutoff",
            "0.5"}, SMALL)), 2, "give --match or --cutoff, not both");
    }

    /** The preview's own names of --policy stand for render flags, and render says which. */
    @Test
    void thePreviewsPolicyNamesPointRenderToItsFlags() {
        assertOneLineError(run("render", EDGES, "--policy", "ipr"), 2, "--policy ipr", "-ipr");
        assertOneLineError(run("render", EDGES, "--policy", "learn"), 2, "--policy learn", "--learn");
    }

    /** A parse error's line without its "(see: lass COMMAND --help)", the one part that names the command. */
    private static String withoutHelpPointer(String line) {
        return line.replaceFirst(" \\(see: lass \\w+ --help\\)$", "");
    }


    @Test
    void badOutputsFailWithoutWritingAnything() throws IOException {
        assertOneLineError(run("render", EDGES, "-o", folder.resolve("no/such/dir/x.png").toString()), 1,
                "does not exist");
        assertOneLineError(run("render", EDGES, "-o", folder.resolve("x.gif").toString()), 2, "x.gif", ".png");
        assertNoFilesIn(folder);
    }

    @Test
    void missingAndMalformedScenesFailWithoutOutput() throws IOException {
        String out = folder.resolve("x.png").toString();
        assertOneLineError(run("render", folder.resolve("none.sc").toString(), "-o", out), 1, "not found", "none.sc");
        String malformed = PROJECT.resolve("src/test/resources/scenes/malformed.sc").toString();
        assertOneLineError(run("render", malformed, "-o", out), 1, "malformed.sc, line 6");
        assertNoFilesIn(folder);
    }

    @Test
    void unknownFlagIsAUsageError() {
        assertOneLineError(run("render", EDGES, "-fast_please"), 2, "-fast_please");
        assertOneLineError(run("bogus"), 2);
    }

    @Test
    void renderPrintsTheSummaryAndWritesTheImageAtomically() throws IOException {
        Path image = folder.resolve("edges.png");
        CliRun run = run("render", EDGES, "-resolution", "32", "24", "-aa", "0", "1", "-threads", "2", "-o", image.toString());
        assertEquals(0, run.code(), run.err());
        RenderResult result = run.result();
        assertEquals(List.of(32, 24), List.of(result.width(), result.height()), run.out());
        assertEquals("bucket", result.sampler(), run.out());
        assertEquals(List.of(0, 1), List.of(result.aaMin(), result.aaMax()), run.out());
        // aa 0 1: one to four eye rays a pixel.
        double perPixel = result.samples().primarySamplesPerPixel();
        assertTrue(perPixel >= 1 && perPixel <= 4, run.out());
        assertTrue(result.samples().totalRays() >= result.samples().eyeRays() && result.samples().eyeRays() >= 32 * 24,
            run.out());
        assertTrue(result.wallTimeNanos() > 0, run.out());
        // What it printed is the summary of that result (its wording: SummaryTextTest).
        assertEquals(SummaryText.of(result).format(), run.out());
        assertTrue(Files.size(image) > 0);
        try (Stream<Path> files = Files.list(folder)) {
            assertArrayEquals(new Path[] {image}, files.toArray(Path[]::new), "only the image, no temporary file");
        }
    }

    @Test
    void helpListsEveryFlagWithDefaults() {
        CliRun root = run("--help");
        assertEquals(0, root.code());
        assertTrue(root.out().contains("render") && root.out().contains("demo"), root.out());
        CliRun render = run("render", "--help");
        assertEquals(0, render.code());
        String[] flags = {"-o", "-aa", "-resolution", "-threads", "-sampler", "-filter", "-contrast", "-samples",
            "-bucket", "-nogui", "-v", "-ipr", "-nogi", "-nocaustics", "-quick_gray", "-quick_normals", "-quick_uvs",
            "-quick_id", "-quick_ambocc", "-buildonly"};
        for (String flag : flags) {
            assertTrue(render.out().contains(flag + " "), flag + " in help");
        }
        assertTrue(render.out().contains("Default: 2"), "verbosity default shown");
        assertTrue(render.out().contains("Default: false"), "boolean defaults shown");
        assertTrue(render.out().contains("Sunflow: 0 0"), "aa default named");
    }

    static Stream<Arguments> jobs() {
        return Stream.of(
            Arguments.of(new PolicyChoice.Stock(), new String[] {}),
            Arguments.of(new PolicyChoice.BuiltIn(Policies.CONTRAST), new String[] {"--policy", "contrast"}),
            Arguments.of(new PolicyChoice.Learned(MODEL, 0.3, null), new String[] {"--adaptive", MODEL.toString(),
                "--cutoff", "0.3"}),
            Arguments.of(new PolicyChoice.Learn(null, 0.2, null), new String[] {"--learn", "--learn-share", "0.2"}));
    }

    /** The front end's one translation: flags render what the typed job that means the same renders. */
    @ParameterizedTest
    @MethodSource("jobs")
    void flagsRenderWhatTheirTypedJobRenders(PolicyChoice policy, String[] flags) throws Exception {
        Path typed = folder.resolve("typed.png");
        Path cli = folder.resolve("cli.png");
        JobRun fromJob = JobRun.of(RenderJob.of(Path.of(EDGES)).withImage(SMALL_IMAGE).withPolicy(policy)
            .withOutputs(Jobs.writing(typed)));
        CliRun fromFlags = run(concat(concat(concat(new String[] {"render", EDGES}, SMALL), flags), "-o", cli.toString()))
            .ok();
        assertEquals(1, fromJob.results().size());
        assertArrayEquals(Files.readAllBytes(cli), Files.readAllBytes(typed));
        RenderResult a = fromJob.result();
        RenderResult b = fromFlags.result();
        assertEquals(b.samples(), a.samples());
        assertEquals(b.sampler(), a.sampler());
        assertEquals(b.lass() == null ? null : b.lass().policy(), a.lass() == null ? null : a.lass().policy());
    }

    /** Render's flags translate into the typed job that means the same (the jobs the preview's tests render). */
    @Test
    void flagsTranslateIntoTheirTypedJob() {
        Path gumbo = PROJECT.resolve("scenes/gumbo_teapot.sc");
        Path model = PROJECT.resolve("models/gumbo_teapot-j48-t0.1.model");
        String[] size = {"-resolution", "160", "90", "-aa", "0", "2", "-threads", "2", "-v", "0"};
        ImageSettings image = Jobs.image(160, 90, 0, 2).withThreads(2);
        List<PolicyChoice> policies = List.of(new PolicyChoice.BuiltIn(Policies.CONTRAST),
            new PolicyChoice.BuiltIn(Policies.ORACLE), new PolicyChoice.Learned(model, null, Backend.AUTO),
            new PolicyChoice.Learned(model, 0.3, Backend.AUTO));
        List<String[]> flags = List.of(new String[] {"--policy", "contrast"}, new String[] {"--policy", "oracle"},
            new String[] {"--adaptive", model.toString()}, new String[] {"--adaptive", model.toString(), "--cutoff", "0.3"});
        for (int i = 0; i < policies.size(); i++) {
            RenderJob job = RenderJob.of(gumbo).withImage(image).withPolicy(policies.get(i));
            List<String> args = List.of(concat(concat(new String[] {gumbo.toString()}, size), flags.get(i)));
            assertEquals(job, Main.sparkJob(args).withImage(job.image()), String.join(" ", flags.get(i)));
        }
    }

    /** {@code --json}: standard output is the JSON alone, one object on one line a frame, each its frame's result. */
    @Test
    void jsonPrintsOneLineAFrameAndNothingElse() {
        CliRun one = run(concat(new String[] {"render", EDGES, "--json"}, SMALL)).ok();
        assertEquals(List.of(ResultJson.write(one.result())), one.out().lines().toList());
        String turntable = PROJECT.resolve("scenes/turntable.java").toString();
        CliRun frames = run("render", turntable, "-resolution", "32", "24", "-aa", "0", "1", "-v", "0", "-anim", "2",
            "3", "--json").ok();
        List<String> lines = frames.out().lines().toList();
        assertEquals(2, lines.size(), frames.out());
        assertEquals(2, frames.results().size());
        for (int i = 0; i < 2; i++) {
            assertEquals(ResultJson.write(frames.results().get(i)), lines.get(i));
            assertEquals(new RenderResult.Frame(2 + i, 2, 3), JsonText.read(lines.get(i), RenderResult.class).frame());
        }
    }

}
