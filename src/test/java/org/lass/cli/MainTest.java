package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.lass.cli.Args.concat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.util.concurrent.TimeUnit;
import java.util.function.Function;
import java.util.zip.ZipEntry;
import java.util.zip.ZipOutputStream;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Nested;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.params.provider.ValueSource;
import org.lass.features.LabelKind;
import org.lass.gui.PreparedPreviews;
import org.lass.gui.PreviewCommand;
import org.lass.gui.PreviewRequest;
import org.lass.render.Outputs;
import org.lass.testkit.Failure;
import org.lass.training.ArffSample;
import org.lass.training.RenderDefaults;
import java.util.ArrayList;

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
 * The command line itself, the one test class that drives argv in this JVM: flags parsed into a job
 * that renders what the same typed job renders, one-line errors with their exit codes, the table of
 * bad input as a user meets it, how a typed failure becomes an exit code and one line, what
 * {@code lass render} and {@code lass train} print (the summary of a result, or {@code --json}: one
 * line a frame), {@code lass preview}'s flags and the help. Every other test builds typed jobs
 * ({@code testkit.JobRun}) or calls the trainer and loaders; only the launcher's process tests run
 * {@code ./lass}.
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

    // ------------------------------------------------------------------ typed failures, as the command line reports them

    /** One bad input, given as flags and as the typed call the flags stand for. */
    record Typed(String name, Function<Path, String[]> args, ThrowingCall call) {
        @Override
        public String toString() {
            return name;
        }
    }

    /** A typed call given the output folder. */
    interface ThrowingCall {
        void run(Path out) throws Exception;
    }

    static List<Typed> typedFailures() {
        RenderJob edges = RenderJob.of(Path.of(EDGES)).withImage(Jobs.image(32, 24, 0, 0));
        return List.of(
            new Typed("malformed scene (SceneException)", o -> render(broken("malformed.sc")),
                o -> JobRun.of(RenderJob.of(Path.of(broken("malformed.sc"))).withImage(Jobs.quiet()
                    .withResolution(32, 24)))),
            new Typed("missing scene file", o -> render(o.resolve("none.sc").toString()),
                o -> JobRun.of(RenderJob.of(o.resolve("none.sc")).withImage(Jobs.quiet().withResolution(32, 24)))),
            new Typed("unknown filter (RenderOptionException)", o -> render(EDGES, "-aa", "0", "0", "-filter", "blurry"),
                o -> JobRun.of(edges.withImage(edges.image().withFilter("blurry")))),
            new Typed("corrupt model (ModelFileException)", o -> render(EDGES, "-aa", "0", "0", "--adaptive",
                fixture("corrupt.model").toString()),
                o -> JobRun.of(edges.withPolicy(new PolicyChoice.Learned(fixture("corrupt.model"), null, null)))),
            new Typed("missing reference (UsageException)", o -> render(EDGES, "-aa", "0", "0", "--reference",
                o.resolve("none.png").toString()),
                o -> JobRun.of(edges.withOutputs(Outputs.NONE.withReference(o.resolve("none.png"))))),
            new Typed("not an ARFF file (IOException)", o -> new String[] {"train", fixture("garbage.arff").toString(), "-o",
                o.resolve("m.model").toString()}, o -> ArffSample.targetOf(fixture("garbage.arff"))));
    }

    /**
     * The typed API refuses bad input with an exception ({@code testkit.Failure}: what the typed tests
     * of bad input, the fuzz suites among them, assert); the command line turns each kind into its
     * exit code (a usage error 2, anything else 1) and the exception's message into its one line.
     */
    @ParameterizedTest(name = "{0}")
    @MethodSource("typedFailures")
    void theCommandLineReportsATypedFailureAsItsExitCodeAndOneLine(Typed c) {
        Failure typed = Failure.of(() -> c.call().run(folder));
        CliRun cli = run(c.args().apply(folder));
        assertEquals(typed.kind().exitCode(), cli.code(), typed + "\n" + cli.err());
        assertEquals("lass: error: " + typed.message(), cli.errorLine(), typed.toString());
    }

    /** {@code lass train}: prints the trainer's report and writes the model and the report beside it. */
    @Test
    void trainPrintsTheReportAndWritesTheModel() throws IOException {
        Path model = folder.resolve("m.model");
        CliRun train = run("train", fixture("paper.arff").toString(), "-o", model.toString(), "--folds", "2",
            "--report").ok();
        assertTrue(train.out().contains("Cross-validation (2 folds"), train.out());
        assertTrue(train.out().contains("a model that never refines scores"), train.out());
        assertTrue(train.out().contains("accuracy alone hides the class imbalance"), train.out());
        assertTrue(train.out().contains("wrote " + model), train.out());
        assertTrue(Files.size(model) > 0 && Files.isRegularFile(model.resolveSibling("m.model.json")));
    }

    // ------------------------------------------------------------------ bad input (docs/robustness.md)

    /** Broken scenes kept for these cases. */
    static final Path BROKEN = PROJECT.resolve("src/test/resources/scenes");
    static final Path HARD_SCENES = PROJECT.resolve("scenes/hard");
    /** A 256x256 texture of the hard scenes, read here as a reference of the wrong size. */
    static final Path FINE_CHECKER = HARD_SCENES.resolve("textures/fine_checker.png");
    /** The bad-input table's size: tiny, Sunflow's log off. */
    static final String[] TINY = {"-resolution", "32", "24", "-v", "0"};

    /** Files the cases read: broken models and ARFFs, a paper-feature model, odd scene files. */
    @TempDir
    static Path fixtures;

    /**
     * One bad input.
     *
     * @param name what is wrong
     * @param code expected exit code
     * @param args the command line, given the fixture and output folders
     * @param fragments text the error line must contain
     */
    record Case(String name, int code, Function<Path, String[]> args, String... fragments) {
        @Override
        public String toString() {
            return name;
        }
    }

    static Path fixture(String name) {
        return fixtures.resolve(name);
    }

    static String broken(String name) {
        return BROKEN.resolve(name).toString();
    }

    private static String[] render(String scene, String... more) {
        // The small size first: a repeated flag takes its last value, so a case's own flags win.
        return concat(concat(new String[] {"render", scene}, TINY), more);
    }

    @BeforeAll
    static void writeFixtures() throws IOException {
        CliRun training = CliRun.of(render(EDGES, "--train", fixture("paper.model").toString(), "--folds", "3",
            "--no-select", "-aa", "0", "2", "--arff", fixture("paper.arff").toString()));
        training.ok();
        byte[] model = Files.readAllBytes(fixture("paper.model"));
        Files.write(fixture("truncated.model"), java.util.Arrays.copyOf(model, model.length / 2));
        Files.write(fixture("corrupt.model"), new byte[] {'P', 'K', 3, 4, 9, 9, 9, 9});
        withoutClassAttribute(fixture("paper.model"), fixture("noclass.model"));
        try (OutputStream file = Files.newOutputStream(fixture("empty-zip.model"));
             ZipOutputStream zip = new ZipOutputStream(file)) {
            zip.putNextEntry(new ZipEntry("readme.txt"));
            zip.write("not a model".getBytes(StandardCharsets.UTF_8));
        }
        Files.writeString(fixture("other.arff"), "@relation x\n@attribute a numeric\n@attribute refine {no,yes}\n@data\n1,no\n");
        Files.writeString(fixture("garbage.arff"), "this is not an ARFF file\n");
        // A lass ARFF whose header lost a colour attribute.
        List<String> lines = Files.readAllLines(fixture("paper.arff"));
        Files.write(fixture("missing-attribute.arff"), lines.stream().filter(l -> !l.startsWith("@attribute c11_b")).toList());
        // The same instances as a score ARFF (the label score instead of the class).
        Files.write(fixture("score.arff"), lines.stream().map(l -> l.startsWith("@attribute refine")
            ? "@attribute label_score numeric" : l.replace("\"target\": \"class\"", "\"target\": \"score\"")
            .replaceAll(",no$", ",0").replaceAll(",yes$", ",0.5")).toList());
        Files.writeString(fixture("empty.sc"), "");
        Files.writeString(fixture("scene.txt"), "image { resolution 32 24 }\n");
        Files.createDirectory(fixture("folder.png"));
        Files.copy(PROJECT.resolve("scenes/hard/empty.sc"), fixture("noise.sc"));
        // Includes that never end, and textures that are not images (issue 15).
        Files.writeString(fixture("self.sc"), "% includes itself\ninclude \"self.sc\"\n");
        Files.writeString(fixture("cycle_a.sc"), "image { resolution 8 6 }\ninclude \"cycle_b.sc\"\n");
        Files.writeString(fixture("cycle_b.sc"), "% the other half of the cycle\n\ninclude \"cycle_a.sc\"\n");
        for (int i = 0; i < 70; i++) {
            Files.writeString(fixture("deep" + i + ".sc"), "include \"deep" + (i + 1) + ".sc\"\n");
        }
        Files.writeString(fixture("deep70.sc"), "image { resolution 8 6 }\n");
        byte[] noise = new byte[3000];
        new java.util.Random(15).nextBytes(noise);
        Files.write(fixture("noise.png"), noise);
        Files.write(fixture("noise.hdr"), noise);
        String scene = Files.readString(PROJECT.resolve("scenes/textured_plane.sc"));
        Files.writeString(fixture("noise-texture.sc"), scene.replace("textures/checker.png", "noise.png"));
        Files.writeString(fixture("noise-light-map.sc"), "image { resolution 8 6 }\n"
            + "camera { type pinhole eye 0 -5 0 target 0 0 0 up 0 0 1 fov 45 aspect 1.3333 }\n"
            + "light {\n  type ibl\n  image \"noise.hdr\"\n  center 0 -1 0\n  up 0 0 1\n  lock true\n  samples 4\n}\n"
            + "shader { name s type diffuse diff 0.5 0.5 0.5 }\nobject { shader s type sphere name ball c 0 0 0 r 1 }\n");
        Files.writeString(fixture("zero-resolution.sc"), Files.readString(PROJECT.resolve("scenes/edges.sc"))
            .replaceFirst("resolution \\d+ \\d+", "resolution 0 0"));
        Files.writeString(fixture("huge-resolution.sc"), Files.readString(PROJECT.resolve("scenes/edges.sc"))
            .replaceFirst("resolution \\d+ \\d+", "resolution 100000 100000"));
        // Out of memory and out of stack: in build() and in a render thread.
        Files.writeString(fixture("oom.java"), "public void build() {\n    long[] all = new long[Integer.MAX_VALUE - 8];\n"
            + "    parameter(\"resolutionX\", all.length);\n}\n");
        Files.writeString(fixture("deep.java"), "int down(int n) {\n    return n == 0 ? 0 : 1 + down(n + 1);\n}\n\n"
            + "public void build() {\n    parameter(\"resolutionX\", down(1));\n}\n");
        String nonFinite = Files.readString(HARD_SCENES.resolve("nonfinite.java"));
        int radiance = nonFinite.indexOf("public Color getRadiance(ShadingState state) {");
        Files.writeString(fixture("oom_shader.java"), nonFinite.substring(0, radiance)
            + "public Color getRadiance(ShadingState state) {\n        long[] all = new long[Integer.MAX_VALUE - 8];\n"
            + "        return new Color(all.length, 0, 0);\n    }\n\n    public Color unused(ShadingState state) {"
            + nonFinite.substring(radiance + "public Color getRadiance(ShadingState state) {".length()));
        // Found by the fuzz suite (org.lass.fuzz): inputs on which Sunflow never returns, or would allocate the heap away.
        String header = "image { resolution 8 6 }\ncamera { type pinhole eye 0 -5 0 target 0 0 0 up 0 0 1 fov 45 aspect 1.3333 }\n"
            + "shader { name s type diffuse diff 0.5 0.5 0.5 }\n";
        Files.writeString(fixture("far.sc"), header + "object { shader s type sphere name far c 1e32 0 0 r 1 }\n");
        // Found by the scene fuzz suite: beside small objects a huge one hangs Sunflow's traversal.
        Files.writeString(fixture("huge.sc"), header + "object { shader s type sphere name small c 0 0 0 r 0.1 }\n"
            + "object { shader s type sphere name huge c 0 1 0 r 1e11 }\n");
        Files.writeString(fixture("first-block-open.sc"), "% cut short\nimage {\n  resolution 8 6\n");
        Files.writeString(fixture("block-open.sc"), header + "object {\n  shader s\n  transform { trans");
        Files.writeString(fixture("name-in-use.sc"), header + "shader { name s type diffuse diff 1 1 1 }\n");
        byte[] png = Files.readAllBytes(FINE_CHECKER);
        Files.write(fixture("huge-header.png"), withPngSize(png, 100_000, 100_000));
        Files.writeString(fixture("huge-texture.sc"), scene.replace("textures/checker.png", "huge-header.png"));
        byte[] arff = Files.readAllBytes(fixture("paper.arff"));
        java.io.ByteArrayOutputStream gz = new java.io.ByteArrayOutputStream();
        try (java.util.zip.GZIPOutputStream out = new java.util.zip.GZIPOutputStream(gz)) {
            out.write(arff);
        }
        Files.write(fixture("truncated.arff.gz"), java.util.Arrays.copyOf(gz.toByteArray(), gz.size() / 2));
        Files.write(fixture("plain.arff.gz"), arff);
    }

    /** The PNG with its header's width and height replaced (and its checksum fixed), pixels unchanged. */
    static byte[] withPngSize(byte[] png, int width, int height) {
        byte[] out = png.clone();
        java.nio.ByteBuffer b = java.nio.ByteBuffer.wrap(out);
        b.putInt(16, width);
        b.putInt(20, height);
        java.util.zip.CRC32 crc = new java.util.zip.CRC32();
        crc.update(out, 12, 17);
        b.putInt(29, (int) crc.getValue());
        return out;
    }

    private static String[] renderAsIs(String scene, Path out) {
        return new String[] {"render", scene, "-v", "0", "-o", out.resolve("x.png").toString()};
    }

    static List<Case> cases() {
        return List.of(
            // Scenes
            new Case("malformed .sc", 1, o -> render(broken("malformed.sc"), "-o", o.resolve("x.png").toString()),
                "malformed.sc, line 6"),
            new Case("missing include", 1, o -> render(broken("missing_include.sc"), "-o", o.resolve("x.png").toString()),
                "line 4", "no_such_part.sc", "not found"),
            new Case("missing texture", 1, o -> render(broken("missing_texture.sc"), "-o", o.resolve("x.png").toString()),
                "line 5", "no_such_texture.png", "not found"),
            new Case("missing scene file", 1, o -> render(o.resolve("none.sc").toString()), "not found", "none.sc"),
            new Case("unknown scene type", 1, o -> render(fixture("scene.txt").toString()), "unknown scene type", ".sc"),
            new Case("empty .sc (no camera)", 1, o -> render(fixture("empty.sc").toString(), "-o",
                o.resolve("x.png").toString()), "empty.sc", "camera"),
            new Case(".java scene does not compile", 1, o -> render(broken("bad.java"), "-o", o.resolve("x.png").toString()),
                "bad.java, line 5", "noSuchMethod"),
            new Case(".java scene throws in build()", 1, o -> render(broken("throws.java"), "-o",
                o.resolve("x.png").toString()), "throws.java", "build()", "line 4", "scene script gave up"),
            new Case("scene that includes itself", 1, o -> render(fixture("self.sc").toString()),
                "self.sc, line 2", "include cycle", "self.sc, line 2 -> self.sc"),
            new Case("include cycle of two files", 1, o -> render(fixture("cycle_a.sc").toString()),
                "cycle_b.sc, line 3", "include cycle: cycle_a.sc, line 2 -> cycle_b.sc, line 3 -> cycle_a.sc"),
            new Case("includes nested deeper than 64", 1, o -> render(fixture("deep0.sc").toString()),
                "deep63.sc, line 1", "nested deeper than 64", "deep0.sc, line 1 ->", "-> deep64.sc"),
            new Case("texture that is not an image", 1, o -> render(fixture("noise-texture.sc").toString(), "-o",
                o.resolve("x.png").toString()), "noise-texture.sc, line 6", "texture \"noise.png\"", "not an image"),
            new Case("light map that is not an HDR image", 1, o -> render(fixture("noise-light-map.sc").toString(), "-o",
                o.resolve("x.png").toString()), "noise-light-map.sc, line 5", "noise.hdr", "not a Radiance HDR image"),
            new Case("scene's own resolution zero", 1, o -> renderAsIs(fixture("zero-resolution.sc").toString(), o),
                "zero-resolution.sc", "resolution 0x0", "1..16384"),
            new Case("scene's own resolution absurd", 1, o -> renderAsIs(fixture("huge-resolution.sc").toString(), o),
                "huge-resolution.sc", "100000x100000"),
            new Case("image larger than the heap", 1, o -> render(EDGES, "-resolution", "16384", "16384", "-aa", "0", "0",
                "-o", o.resolve("x.png").toString()), "16384x16384", "needs about", "heap", "LASS_JAVA_OPTS=-Xmx"),
            new Case("training buffers larger than the heap", 1, o -> render(EDGES, "-resolution", "4000", "4000", "-aa",
                "0", "5", "--train", o.resolve("m.model").toString(), "--max-instances", "100000000"),
                "training instances", "LASS_JAVA_OPTS=-Xmx"),
            new Case("out of memory while loading", 1, o -> render(fixture("oom.java").toString(), "-o",
                o.resolve("x.png").toString()), "out of memory", "heap", "LASS_JAVA_OPTS=-Xmx"),
            new Case("out of memory in a render thread", 1, o -> render(fixture("oom_shader.java").toString(), "-o",
                o.resolve("x.png").toString()), "out of memory", "LASS_JAVA_OPTS=-Xmx"),
            new Case("out of memory in lass's render threads", 1, o -> render(fixture("oom_shader.java").toString(),
                "--policy", "full", "-o", o.resolve("x.png").toString()), "out of memory", "LASS_JAVA_OPTS=-Xmx"),
            new Case("stack overflow", 1, o -> render(fixture("deep.java").toString()), "stack overflow"),
            new Case("object beyond the coordinates Sunflow can trace", 1, o -> render(fixture("far.sc").toString()),
                "far.sc", "object \"far\"", "1.0E32", "beyond"),
            new Case("object 10^12 times the size of another", 1, o -> render(fixture("huge.sc").toString()),
                "huge.sc", "object \"huge\"", "beyond"),
            new Case("file ends inside its first block", 1, o -> render(fixture("first-block-open.sc").toString()),
                "first-block-open.sc, line 2", "not closed"),
            new Case("file ends inside a later block", 1, o -> render(fixture("block-open.sc").toString()),
                "block-open.sc, line", "'{' of line 6 is not closed"),
            new Case("Sunflow's warning about a name in use", 1, o -> render(fixture("name-in-use.sc").toString()),
                "name-in-use.sc, line 4", "name is already in use"),
            new Case("texture whose header claims 100000x100000", 1, o -> render(fixture("huge-texture.sc").toString()),
                "huge-texture.sc, line 6", "100000x100000", "too large"),
            new Case("reference whose header claims 100000x100000", 2, o -> render(EDGES, "--reference",
                fixture("huge-header.png").toString()), "100000x100000", "32x24"),
            // Names
            new Case("unknown sampler", 2, o -> render(EDGES, "-sampler", "magic", "-o", o.resolve("x.png").toString()),
                "magic", "bucket"),
            new Case("unknown filter", 2, o -> render(EDGES, "-filter", "blurry"), "blurry", "gaussian"),
            new Case("unknown bucket order", 2, o -> render(EDGES, "-bucket", "32", "zigzag"), "zigzag", "hilbert"),
            new Case("unknown policy", 2, o -> render(EDGES, "--policy", "magic"), "magic", "full"),
            new Case("two policy choices", 2, o -> render(EDGES, "--learn", "--policy", "full"), "--policy", "--learn",
                "mutually exclusive"),
            new Case("unknown label", 2, o -> render(EDGES, "--policy", "oracle", "--label", "psnr"), "psnr", "mean"),
            new Case("unknown feature set", 2, o -> render(EDGES, "--learn", "--features", "all"), "all", "context"),
            new Case("unknown classifier", 2, o -> render(EDGES, "--train", o.resolve("m.model").toString(),
                "--classifier", "weka.classifiers.Nope"), "weka.classifiers.Nope"),
            new Case("unknown classifier (train)", 2, o -> new String[] {"train", fixture("paper.arff").toString(), "-o",
                o.resolve("m.model").toString(), "--classifier", "nope"}, "nope"),
            new Case("unknown target", 2, o -> render(EDGES, "--train", o.resolve("m.model").toString(),
                "--target", "regression"), "regression", "class or score"),
            new Case("target without --train", 2, o -> render(EDGES, "--target", "score"), "--target", "--train"),
            new Case("class classifier for a score target", 2, o -> render(EDGES, "--train", o.resolve("m.model").toString(),
                "--target", "score", "--classifier", "j48"), "j48", "predicts a class"),
            new Case("score classifier for a class target", 2, o -> render(EDGES, "--train", o.resolve("m.model").toString(),
                "--classifier", "m5p"), "m5p", "predicts a number"),
            new Case("error balance for a class target", 2, o -> render(EDGES, "--train", o.resolve("m.model").toString(),
                "--balance", "error"), "--balance error", "score"),
            new Case("cost balance for a score target", 2, o -> render(EDGES, "--train", o.resolve("m.model").toString(),
                "--target", "score", "--classifier", "reptree", "--balance", "cost"), "--balance cost"),
            new Case("unknown balance", 2, o -> render(EDGES, "--train", o.resolve("m.model").toString(),
                "--balance", "fair"), "fair", "error"),
            new Case("class classifier on a score ARFF (train)", 2, o -> new String[] {"train", fixture("score.arff").toString(),
                "-o", o.resolve("m.model").toString(), "--classifier", "nb"}, "nb", "label score"),
            new Case("error balance on a class ARFF (train)", 2, o -> new String[] {"train", fixture("paper.arff").toString(),
                "-o", o.resolve("m.model").toString(), "--balance", "error"}, "--balance error"),
            new Case("bad options of a known classifier", 2, o -> render(EDGES, "--train", o.resolve("m.model").toString(),
                "--classifier", "j48 -Q banana"), "banana"),
            new Case("--adaptive with --train", 2, o -> render(EDGES, "--adaptive", fixture("paper.model").toString(),
                "--train", o.resolve("m.model").toString()), "--adaptive", "--train"),
            new Case("a lass policy with -sampler", 2, o -> render(EDGES, "--policy", "full", "-sampler", "bucket"),
                "-sampler"),
            new Case("model whose header has no class", 1, o -> render(EDGES, "--adaptive", fixture("noclass.model")
                .toString()), "noclass.model"),
            new Case("unknown back end", 2, o -> render(EDGES, "--adaptive", fixture("paper.model").toString(),
                "--backend", "gpu"), "gpu"),
            new Case("unknown output format", 2, o -> render(EDGES, "-o", o.resolve("x.gif").toString()), "x.gif", ".png"),
            new Case("heatmap not a PNG", 2, o -> render(EDGES, "--heatmap", o.resolve("h.jpg").toString()), "h.jpg"),
            // Numbers
            new Case("negative resolution", 2, o -> render(EDGES, "-resolution", "-3", "24"), "width", "-3"),
            new Case("zero height", 2, o -> render(EDGES, "-resolution", "32", "0"), "height"),
            new Case("absurd resolution", 2, o -> render(EDGES, "-resolution", "100000", "24"), "16384"),
            new Case("aa above 5", 2, o -> render(EDGES, "-aa", "6", "6"), "-4", "5"),
            new Case("aa below -4", 2, o -> render(EDGES, "-aa", "-5", "0"), "-4"),
            new Case("aa min above max", 2, o -> render(EDGES, "-aa", "2", "1"), "min <= max"),
            new Case("zero samples", 2, o -> render(EDGES, "-samples", "0"), "samples"),
            new Case("negative threads", 2, o -> render(EDGES, "-threads", "-1"), "threads"),
            new Case("negative contrast", 2, o -> render(EDGES, "-contrast", "-1"), "contrast"),
            new Case("zero bucket size", 2, o -> render(EDGES, "-bucket", "0", "hilbert"), "bucket size"),
            new Case("negative threshold", 2, o -> render(EDGES, "--policy", "oracle", "--threshold", "-0.1"), "--threshold"),
            new Case("NaN threshold", 2, o -> render(EDGES, "--policy", "oracle", "--threshold", "NaN"), "--threshold", "NaN"),
            new Case("cutoff above 1", 2, o -> render(EDGES, "--adaptive", fixture("paper.model").toString(),
                "--cutoff", "1.5"), "--cutoff", "1.5"),
            new Case("not a number", 2, o -> render(EDGES, "-resolution", "wide", "24"), "wide"),
            new Case("training at one depth", 2, o -> render(EDGES, "--train", o.resolve("m.model").toString(),
                "-aa", "0", "0"), "nothing to learn"),
            // Learning inside the render
            new Case("--learn with --adaptive", 2, o -> render(EDGES, "--learn", "--adaptive",
                fixture("paper.model").toString()), "--learn", "--adaptive"),
            new Case("--learn with --train", 2, o -> render(EDGES, "--learn", "--train", o.resolve("m.model").toString()),
                "--learn", "--train"),
            new Case("learning share 0", 2, o -> render(EDGES, "--learn", "--learn-share", "0"), "--learn-share", "(0, 1)"),
            new Case("learning share 1", 2, o -> render(EDGES, "--learn", "--learn-share", "1"), "--learn-share", "(0, 1)"),
            new Case("learning share NaN", 2, o -> render(EDGES, "--learn", "--learn-share", "NaN"), "--learn-share"),
            new Case("learning share without --learn", 2, o -> render(EDGES, "--learn-share", "0.2"), "--learn-share",
                "needs --learn"),
            new Case("--save-model without --learn", 2, o -> render(EDGES, "--save-model", o.resolve("m.model").toString()),
                "--save-model", "needs --learn"),
            new Case("learning at one depth", 2, o -> render(EDGES, "--learn", "-aa", "0", "0"), "nothing to learn"),
            new Case("learning with a class cutoff above 1", 2, o -> render(EDGES, "--learn", "--cutoff", "2"), "--cutoff"),
            // Output paths
            new Case("output folder missing", 1, o -> render(EDGES, "-o", o.resolve("no/such/x.png").toString()),
                "does not exist"),
            new Case("output is a folder", 1, o -> render(EDGES, "-o", fixture("folder.png").toString()), "folder.png"),
            new Case("model output folder missing", 2, o -> render(EDGES, "--train", o.resolve("no/m.model").toString()),
                "does not exist"),
            new Case("train output folder missing", 2, o -> new String[] {"train", fixture("paper.arff").toString(), "-o",
                o.resolve("no/m.model").toString()}, "does not exist"),
            // Models
            new Case("missing model", 2, o -> render(EDGES, "--adaptive", o.resolve("none.model").toString()),
                "not found", "none.model"),
            new Case("truncated model", 1, o -> render(EDGES, "--adaptive", fixture("truncated.model").toString(),
                "-o", o.resolve("x.png").toString()), "not a lass model file", "truncated.model"),
            new Case("corrupt model", 1, o -> render(EDGES, "--adaptive", fixture("corrupt.model").toString()),
                "not a lass model file", "corrupt.model"),
            new Case("zip that is not a model", 1, o -> render(EDGES, "--adaptive", fixture("empty-zip.model").toString()),
                "not a lass model file", "info.json"),
            new Case("model of another feature set", 1, o -> render(EDGES, "--adaptive", fixture("paper.model").toString(),
                "--features", "extended", "-o", o.resolve("x.png").toString()), "paper", "extended"),
            new Case("model of another depth", 1, o -> render(EDGES, "--adaptive", fixture("paper.model").toString(),
                "-aa", "0", "3"), "depth 2", "depth 3"),
            new Case("model of another threshold", 1, o -> render(EDGES, "--adaptive", fixture("paper.model").toString(),
                "--threshold", "0.3"), "threshold"),
            // ARFF
            new Case("ARFF with a wrong header", 1, o -> new String[] {"train", fixture("other.arff").toString(), "-o",
                o.resolve("m.model").toString()}, "not a lass ARFF", "level"),
            new Case("ARFF missing an attribute", 1, o -> new String[] {"train", fixture("missing-attribute.arff").toString(),
                "-o", o.resolve("m.model").toString()}, "missing-attribute.arff"),
            new Case("not an ARFF file", 1, o -> new String[] {"train", fixture("garbage.arff").toString(), "-o",
                o.resolve("m.model").toString()}, "not an ARFF file"),
            new Case("truncated .arff.gz", 1, o -> new String[] {"train", fixture("truncated.arff.gz").toString(), "-o",
                o.resolve("m.model").toString()}, "truncated.arff.gz", "line", "truncated"),
            new Case(".arff.gz that is not gzip", 1, o -> new String[] {"train", fixture("plain.arff.gz").toString(), "-o",
                o.resolve("m.model").toString()}, "plain.arff.gz", "GZIP"),
            new Case("ARFFs of different attributes (train)", 2, o -> new String[] {"train", fixture("paper.arff").toString(),
                fixture("missing-attribute.arff").toString(), "-o", o.resolve("m.model").toString()},
                "missing-attribute.arff", "paper.arff", "different attributes"),
            new Case("missing ARFF", 2, o -> new String[] {"train", o.resolve("none.arff").toString(), "-o",
                o.resolve("m.model").toString()}, "not found"),
            // Reference images
            new Case("missing reference", 2, o -> render(EDGES, "--reference", o.resolve("none.png").toString()),
                "not found"),
            new Case("reference of another size", 2, o -> render(EDGES, "--reference",
                FINE_CHECKER.toString()), "256x256", "32x24"));
    }

    /**
     * The one table of bad input, through the command line as a user meets it: each case gives one
     * line starting {@code lass: error:} that names the problem, the expected exit code (1 failure,
     * 2 usage), no stack trace, and leaves no file behind in the output folder.
     */
    @ParameterizedTest(name = "{0}")
    @MethodSource("cases")
    @Timeout(value = 30, unit = TimeUnit.SECONDS)
    void oneLineNonZeroExitNoFiles(Case c) throws IOException {
        Path out = folder;
        String[] args = c.args().apply(out);
        CliRun r = CliRun.of(args);
        String line = r.errorLine();
        assertEquals(c.code(), r.code(), String.join(" ", args) + "\n" + r.err());
        for (String fragment : c.fragments()) {
            assertTrue(line.contains(fragment), "'" + fragment + "' in: " + line);
        }
        assertEquals("", r.out(), "no summary on failure");
        assertEquals(List.of(), filesIn(out), "nothing written");
        assertTrue(filesIn(fixtures).stream().noneMatch(p -> p.getFileName().toString().startsWith(".")),
            "no temporary file left: " + filesIn(fixtures));
    }

    private static List<Path> filesIn(Path dir) throws IOException {
        try (java.util.stream.Stream<Path> files = Files.list(dir)) {
            return files.sorted().toList();
        }
    }

    /** A copy of a model file whose stored header lacks the class attribute. */
    static void withoutClassAttribute(Path model, Path target) throws IOException {
        try (java.util.zip.ZipInputStream in = new java.util.zip.ZipInputStream(Files.newInputStream(model));
             ZipOutputStream out = new ZipOutputStream(Files.newOutputStream(target))) {
            for (ZipEntry e; (e = in.getNextEntry()) != null; ) {
                byte[] bytes = in.readAllBytes();
                if (e.getName().equals("header.arff")) {
                    String text = new String(bytes, StandardCharsets.UTF_8);
                    bytes = text.replaceAll("(?m)^@attribute refine .*$", "").getBytes(StandardCharsets.UTF_8);
                    assertTrue(!text.equals(new String(bytes, StandardCharsets.UTF_8)),
                        "header.arff has no class attribute line to remove");
                }
                out.putNextEntry(new ZipEntry(e.getName()));
                out.write(bytes);
                out.closeEntry();
            }
        }
    }

    // ------------------------------------------------------------------ lass preview

    /** {@code lass preview}'s flags: checked before any window opens, one-line errors, exit codes. */
    @Nested
    class Preview {
        private CliRun lass(String... args) {
            return CliRun.of(args);
        }

        private PreviewCommand parsed(String... args) {
            PreviewCommand command = new PreviewCommand();
            new CommandLine(command).parseArgs(args);
            return command;
        }

        private PreparedPreviews.Prepared prepared(String... args) throws java.io.IOException {
            return PreparedPreviews.of(parsed(args));
        }

        @Test
        void flagsBecomeARequest() throws Exception {
            Path scene = PreparedPreviews.spheres(folder, 32, 24, 0, 1);
            PreparedPreviews.Prepared prepared = prepared(scene.toString(), "--policy", "oracle", "--threshold", "0.02",
                    "-aa", "0", "2", "-resolution", "40", "30", "-threads", "1");
            PreviewRequest request = prepared.request();
            assertEquals(scene, request.scene());
            assertEquals(new org.lass.render.PolicyChoice.BuiltIn(Policies.ORACLE), request.policy().policy());
            assertEquals(0.02, request.labels().threshold());
            assertEquals(LabelKind.MEAN, request.job().labelRule().kind(), "render's default label");
            assertEquals(LabelKind.MSE, prepared(scene.toString(), "--policy", "oracle", "--label", "mse")
                    .request().labels().label());
            assertEquals(0, request.image().aaMin());
            assertEquals(2, request.image().aaMax());
            assertEquals(40, request.image().width());
            assertEquals(30, request.image().height());
            assertEquals(1, request.image().threads());
            assertNull(prepared.reference());

            PreparedPreviews.Prepared noScene = prepared();
            assertNull(noScene.request(), "without a scene nothing renders until one is opened");
            assertTrue(noScene.template().policy().is(Policies.CONTRAST));

            PreparedPreviews.Prepared training = prepared(scene.toString(), "--train", "m.model");
            assertEquals(new org.lass.render.PolicyChoice.BuiltIn(Policies.FULL), training.request().policy().policy());
            assertTrue(training.request().policy().note().contains("--train m.model"));

            PreviewRequest learn = prepared(scene.toString(), "--learn").request();
            assertTrue(learn.policy().isLearn());
            assertEquals(RenderDefaults.LEARN_THRESHOLD, learn.job().labelRule().threshold(), "render --learn's label threshold");
            assertTrue(prepared(scene.toString(), "--policy", "ipr").request().policy().isIpr());
            assertEquals("ipr", prepared(scene.toString(), "--policy", "ipr").request().job().image().sampler(),
                    "render -sampler ipr");
            assertTrue(prepared(scene.toString(), "--policy", "learn").request().policy().isLearn(),
                    "the preview's spelling of --learn");
            PreviewRequest repeated = prepared(scene.toString(), "-resolution", "20", "10", "-resolution", "40", "30", "-aa",
                    "0", "0", "-aa", "1", "2").request();
            assertEquals(40, repeated.image().width(), "the last -resolution wins, as in render");
            assertEquals(1, repeated.image().aaMin());
            assertEquals(2, repeated.image().aaMax());
            assertEquals(RenderDefaults.THRESHOLD, prepared(scene.toString(), "--policy", "oracle")
                    .request().job().labelRule().threshold(), "render's default threshold");
        }

        /** The job a preview renders is the one {@code lass render} builds from the same flags. */
        @ParameterizedTest
        @ValueSource(strings = {"--policy oracle --threshold 0.02 --label mse", "--learn", "--quality 40",
            "--learn --quality 35.5", "--learn --cutoff 0.3", "--adaptive MODEL", "--adaptive MODEL --cutoff 0.4",
            "--adaptive MODEL --quality 40"})
        void theFlagsMakeRendersJob(String flags) throws Exception {
            Path scene = PreparedPreviews.spheres(folder, 32, 24, 0, 2);
            String model = ProjectDir.resolve("models/spheres-j48-t0.1.model").toString();
            List<String> args = new ArrayList<>(List.of(scene.toString(), "-aa", "0", "2", "-resolution", "32", "24",
                    "-threads", "1"));
            for (String flag : flags.split(" ")) {
                args.add(flag.equals("MODEL") ? model : flag);
            }
            org.lass.render.RenderJob preview = prepared(args.toArray(String[]::new)).request().job();
            org.lass.render.RenderJob render = org.lass.cli.Main.sparkJob(args);
            assertEquals(render.policy(), preview.policy(), flags);
            assertEquals(render.labels(), preview.labels(), flags);
            assertEquals(render.training(), preview.training(), flags);
            assertEquals(render.image().withSampler(null), preview.image().withSampler(null), flags);
        }

        @Test
        void qualityGetsRendersRulesAndMessages() throws Exception {
            Path scene = PreparedPreviews.spheres(folder, 32, 24, 0, 2);
            assertEquals(40.0, prepared(scene.toString(), "--quality", "40").request().policy().policy().quality());
            String[][] cases = {
                {"--quality", "0"},
                {"--quality", "100.5"},
                {"--quality", "NaN"},
                {"--quality", "40", "--policy", "full"},
                {"--quality", "40", "--policy", "ipr"},
                {"--quality", "40", "--train", "m.model"},
                {"--quality", "40", "--learn", "--cutoff", "0.3"},
                {"--quality", "forty"},
            };
            for (String[] flags : cases) {
                String[] args = new String[flags.length + 2];
                args[0] = "preview";
                args[1] = scene.toString();
                System.arraycopy(flags, 0, args, 2, flags.length);
                CliRun preview = lass(args);
                assertEquals(2, preview.code(), String.join(" ", args) + " -> " + preview.err());
                assertEquals(1, preview.err().strip().lines().count(), preview.err());
                args[0] = "render";
                CliRun render = lass(args);
                assertEquals(2, render.code(), String.join(" ", args) + " -> " + render.err());
                if (!flags[flags.length - 1].equals("ipr")) {
                    assertEquals(withoutHelpPointer(render.errorLine()), withoutHelpPointer(preview.errorLine()), "render's message for "
                            + String.join(" ", flags));
                }
            }
        }

        @Test
        void badFlagsAreUsageErrors() throws Exception {
            Path scene = PreparedPreviews.spheres(folder, 32, 24, 0, 1);
            // Besides the values aBadValueReadsTheSameFromEveryCommand holds to render's message.
            String[][] cases = {
                {"--policy", "sharpest"},
                {"--policy", "full", "--adaptive", "m.model"},
                {"--train", "m.model", "--adaptive", "m.model"},
                {"--learn", "--policy", "full"},
                {"--cutoff", "1.5"},
                {"-aa", "2", "0"},
                {"-resolution", "0", "10"},
                {"-resolution", "20000", "10"},
                {"-v", "9"},
                {"--cutoff", "-1"},
                {folder.resolve("missing.sc").toString()},
            };
            for (String[] flags : cases) {
                String[] args = new String[flags.length + 2];
                args[0] = "preview";
                args[1] = flags[0].startsWith("-") ? scene.toString() : "--threshold=0.1";
                System.arraycopy(flags, 0, args, 2, flags.length);
                CliRun run = lass(args);
                assertEquals(2, run.code(), String.join(" ", args) + " -> " + run.err());
                assertTrue(run.err().startsWith("lass: error: "), run.err());
                assertEquals(1, run.err().strip().lines().count(), run.err());
            }
            assertTrue(lass("preview", "--policy", "sharpest").err().contains("unknown policy 'sharpest'"));
            assertTrue(lass("preview", scene.toString(), "-resolution", "20000", "10").err()
                    .contains("image width must be 1..16384 pixels, got 20000"), "render's resolution limit");
            assertThrows(CommandLine.ParameterException.class, () -> parsed("--policy", "sharpest"),
                    "--policy is converted as render converts it, while parsing");
        }

        @Test
        void unreadableInputsFailInOneLine() {
            CliRun reference = lass("preview", "--reference", folder.resolve("ref.png").toString());
            assertEquals(1, reference.code(), reference.err());
            assertTrue(reference.err().contains("ref.png"), reference.err());
            CliRun model = lass("preview", "--adaptive", folder.resolve("m.model").toString());
            assertEquals(1, model.code(), model.err());
            assertTrue(model.err().contains("m.model"), model.err());
            assertEquals(1, model.err().strip().lines().count(), model.err());
            assertThrows(java.io.IOException.class,
                    () -> prepared("--reference", folder.resolve("ref.png").toString()));
        }

        @Test
        void withoutADisplayThePreviewSaysSo() throws Exception {
            Assumptions.assumeTrue(System.getenv("DISPLAY") == null, "a DISPLAY is set: this would open a window");
            Path scene = PreparedPreviews.spheres(folder, 32, 24, 0, 1);
            CliRun run = lass("preview", scene.toString());
            assertEquals(1, run.code(), run.err());
            assertTrue(run.err().contains("needs a display"), run.err());
        }

        @Test
        void helpListsTheFlags() {
            CliRun run = lass("preview", "--help");
            assertEquals(0, run.code());
            for (String flag : new String[] {"--adaptive", "--train", "--policy", "-aa", "-resolution", "--reference",
                "--threshold", "--cutoff", "--quality"}) {
                assertTrue(run.out().contains(flag), flag + " missing from:\n" + run.out());
            }
        }
    }
}
