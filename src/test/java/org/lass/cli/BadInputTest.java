package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.lass.cli.Args.concat;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.function.Function;
import java.util.zip.ZipEntry;
import java.util.zip.ZipOutputStream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.lass.testkit.ProjectDir;

/**
 * The one table of bad input, through the command line as a user meets it: each case gives one
 * line starting {@code lass: error:} that names the problem, the expected exit code (1 failure,
 * 2 usage), no stack trace, and leaves no file behind in the output folder.
 */
@Timeout(value = 30, unit = TimeUnit.SECONDS)
class BadInputTest {
    static final Path PROJECT = ProjectDir.path();
    /** Broken scenes kept for these cases. */
    static final Path BROKEN = PROJECT.resolve("src/test/resources/scenes");
    static final Path HARD_SCENES = PROJECT.resolve("scenes/hard");
    /** A 256x256 texture of the hard scenes, read here as a reference of the wrong size. */
    static final Path FINE_CHECKER = HARD_SCENES.resolve("textures/fine_checker.png");
    static final String EDGES = PROJECT.resolve("scenes/edges.sc").toString();
    static final String[] SMALL = {"-resolution", "32", "24", "-v", "0"};

    /** Files the cases read: broken models and ARFFs, a paper-feature model, odd scene files. */
    @TempDir
    static Path fixtures;

    /** Where each case would write its output; must stay empty. */
    @TempDir
    Path out;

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
        return concat(concat(new String[] {"render", scene}, SMALL), more);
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
            new Case("missing ARFF", 2, o -> new String[] {"train", o.resolve("none.arff").toString(), "-o",
                o.resolve("m.model").toString()}, "not found"),
            // Reference images
            new Case("missing reference", 2, o -> render(EDGES, "--reference", o.resolve("none.png").toString()),
                "not found"),
            new Case("reference of another size", 2, o -> render(EDGES, "--reference",
                FINE_CHECKER.toString()), "256x256", "32x24"));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("cases")
    void oneLineNonZeroExitNoFiles(Case c) throws IOException {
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

    private static List<Path> filesIn(Path folder) throws IOException {
        try (java.util.stream.Stream<Path> files = Files.list(folder)) {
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
}
