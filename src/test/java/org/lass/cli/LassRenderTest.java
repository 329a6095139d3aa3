package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.lass.testkit.Args.concat;

import java.awt.image.BufferedImage;
import java.io.IOException;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * lass's render flags through the command line: policies against stock renders, training a model on
 * a small scene and rendering with it, and the errors of bad flags, models and paths.
 */
class LassRenderTest {
    static final String GLASS = MainTest.PROJECT.resolve("scenes/glass.sc").toString();
    static final String EDGES = MainTest.EDGES;
    static final String[] SMALL = {"-resolution", "48", "36", "-aa", "0", "2", "-filter", "gaussian", "-v", "0"};

    @TempDir
    static Path shared;
    static Path model;
    static Path reference;
    static CliRun training;

    @TempDir
    Path folder;

    /** One model, trained once for the tests that use it: J48, extended features, T = 0.02. */
    @BeforeAll
    static void trainModel() {
        model = shared.resolve("glass-j48.model");
        reference = shared.resolve("full.png");
        training = MainTest.run(concat(new String[] {"render", GLASS, "--train", model.toString(), "--features",
            "extended", "--threshold", "0.02", "--folds", "3", "-o", reference.toString()}, SMALL));
    }


    /**
     * Asserts that {@code run} took fewer than {@code maxShare} of {@code fullRun}'s grid samples per
     * pixel and reached more than {@code minPsnr} against its reference; prints what it measured.
     */
    static void assertFewerSamplesAtPsnr(String what, CliRun run, CliRun fullRun, double maxShare,
                                         double minPsnr) {
        double samples = run.session().gridSamplesPerPixel();
        double fullSamples = fullRun.session().gridSamplesPerPixel();
        double psnr = run.error().psnr();
        System.out.println(what + " measured: " + samples + " of " + fullSamples + " samples/px at " + psnr + " dB");
        org.junit.jupiter.api.Assertions.assertTrue(samples < maxShare * fullSamples, samples + " vs " + fullSamples);
        org.junit.jupiter.api.Assertions.assertTrue(psnr > minPsnr, "PSNR " + psnr);
    }

    static int[] pixels(Path png) throws IOException {
        BufferedImage image = ImageIO.read(png.toFile());
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    @Test
    void trainingWritesModelReportAndFullDepthImage() throws IOException {
        assertEquals(0, training.code(), training.err());
        assertTrue(Files.size(model) > 100);
        assertTrue(Files.exists(Path.of(model + ".json")));
        assertTrue(training.err().contains("accuracy alone hides the class imbalance"), training.err());
        // No temporary ARFF is left beside the model.
        try (Stream<Path> files = Files.list(shared)) {
            assertEquals(List.of(), files.filter(p -> p.getFileName().toString().contains(".arff")).toList());
        }
        // The training image is the full-depth render: equal to Sunflow's aa 2 2.
        Path stock = folder.resolve("stock.png");
        CliRun r = MainTest.run("render", GLASS, "-resolution", "48", "36", "-aa", "2", "2", "-filter",
            "gaussian", "-v", "0", "-o", stock.toString());
        assertEquals(0, r.code(), r.err());
        assertArrayEquals(pixels(stock), pixels(reference));
    }

    @Test
    void learnedRenderTakesFewerSamplesAndStaysCloseToFullDepth() throws IOException {
        CliRun compiled = MainTest.run(concat(new String[] {"render", GLASS, "--adaptive", model.toString(),
            "--reference", reference.toString(), "--heatmap", folder.resolve("h.png").toString(), "-o",
            folder.resolve("compiled.png").toString()}, SMALL));
        assertEquals(0, compiled.code(), compiled.err());
        assertTrue(compiled.session().model().contains("compiled J48"), compiled.session().model());
        double samples = compiled.session().gridSamplesPerPixel();
        double psnr = compiled.error().psnr();
        double fullSamples = training.session().gridSamplesPerPixel();
        assertTrue(samples < 0.8 * fullSamples, "learned " + samples + " vs full " + fullSamples);
        // Measured 40+ dB on this scene; a policy refining at random would fall well below 30.
        assertTrue(psnr > 33, "PSNR " + psnr);
        assertTrue(Files.size(folder.resolve("h.png")) > 0);

        CliRun weka = MainTest.run(concat(new String[] {"render", GLASS, "--adaptive", model.toString(),
            "--backend", "weka", "-o", folder.resolve("weka.png").toString()}, SMALL));
        assertEquals(0, weka.code(), weka.err());
        assertEquals(samples, weka.session().gridSamplesPerPixel());
        assertArrayEquals(pixels(folder.resolve("compiled.png")), pixels(folder.resolve("weka.png")),
            "compiled and Weka back ends must give the same image");
    }

    @Test
    void contrastPolicyEqualsStockAndOracleIsCheaperThanFull() throws IOException {
        Path stock = folder.resolve("stock.png");
        Path lass = folder.resolve("lass.png");
        assertEquals(0, MainTest.run(concat(new String[] {"render", EDGES, "-o", stock.toString()}, SMALL)).code());
        CliRun r = MainTest.run(concat(new String[] {"render", EDGES, "--policy", "contrast", "-o",
            lass.toString(), "--reference", stock.toString()}, SMALL));
        assertEquals(0, r.code(), r.err());
        assertArrayEquals(pixels(stock), pixels(lass));
        assertEquals(Double.POSITIVE_INFINITY, r.error().psnr());
        CliRun oracle = MainTest.run(concat(new String[] {"render", GLASS, "--policy", "oracle", "--threshold",
            "0.02", "--reference", reference.toString()}, SMALL));
        assertEquals(0, oracle.code(), oracle.err());
        assertTrue(oracle.session().gridSamplesPerPixel() < training.session().gridSamplesPerPixel());
        assertTrue(oracle.session().oracleLookAheadSamples() > 0, oracle.out());
    }

    @Test
    void badLassFlagsGiveOneLineAndExitCode() throws IOException {
        Path corrupt = folder.resolve("corrupt.model");
        Files.write(corrupt, new byte[] {1, 2, 3, 4, 5});
        Path truncated = folder.resolve("truncated.model");
        byte[] bytes = Files.readAllBytes(model);
        Files.write(truncated, java.util.Arrays.copyOf(bytes, bytes.length / 2));
        String[][] usage = {
            {"render", EDGES, "--policy", "magic"},
            {"render", EDGES, "--train", folder.resolve("m.model").toString(), "-aa", "0", "0"},
            {"render", EDGES, "--train", folder.resolve("no/such/dir/m.model").toString()},
            {"render", EDGES, "--train", folder.resolve("m.model").toString(), "--classifier", "weka.classifiers.Nope"},
            {"render", EDGES, "--train", folder.resolve("m.model").toString(), "--classifier", "j48 -Q banana"},
            {"render", EDGES, "--adaptive", model.toString(), "--cutoff", "1.5"},
            {"render", EDGES, "--adaptive", model.toString(), "--train", folder.resolve("m.model").toString()},
            {"render", EDGES, "--policy", "full", "-sampler", "bucket"},
            {"render", EDGES, "--heatmap", folder.resolve("h.jpg").toString()},
        };
        for (String[] args : usage) {
            CliRun r = MainTest.run(concat(args, "-resolution", "32", "24", "-v", "0"));
            assertEquals(2, r.code(), String.join(" ", args) + "\n" + r.err());
            assertOneErrorLine(r, args);
        }
        Path noClass = folder.resolve("noclass.model");
        withoutClassAttribute(model, noClass);
        String[][] failures = {
            {"render", EDGES, "--adaptive", noClass.toString()},
            {"render", EDGES, "--adaptive", folder.resolve("missing.model").toString()},
            {"render", EDGES, "--adaptive", corrupt.toString()},
            {"render", EDGES, "--adaptive", truncated.toString()},
            {"render", EDGES, "--adaptive", model.toString(), "-aa", "0", "3"},
            {"render", EDGES, "--adaptive", model.toString(), "--features", "paper"},
        };
        for (String[] args : failures) {
            CliRun r = MainTest.run(concat(args, "-resolution", "32", "24", "-v", "0"));
            assertTrue(r.code() != 0, String.join(" ", args));
            assertOneErrorLine(r, args);
        }
        try (Stream<Path> files = Files.list(folder)) {
            assertFalse(files.anyMatch(p -> p.getFileName().toString().startsWith("m.model")), "no partial model");
        }
    }

    /** A copy of a model file whose stored header lacks the class attribute. */
    static void withoutClassAttribute(Path model, Path target) throws IOException {
        try (java.util.zip.ZipInputStream in = new java.util.zip.ZipInputStream(Files.newInputStream(model));
             java.util.zip.ZipOutputStream out = new java.util.zip.ZipOutputStream(Files.newOutputStream(target))) {
            for (java.util.zip.ZipEntry e; (e = in.getNextEntry()) != null; ) {
                byte[] bytes = in.readAllBytes();
                if (e.getName().equals("header.arff")) {
                    String text = new String(bytes, java.nio.charset.StandardCharsets.UTF_8);
                    bytes = text.replaceAll("(?m)^@attribute refine .*$", "")
                        .getBytes(java.nio.charset.StandardCharsets.UTF_8);
                    assertFalse(text.equals(new String(bytes, java.nio.charset.StandardCharsets.UTF_8)),
                        "header.arff has no class attribute line to remove");
                }
                out.putNextEntry(new java.util.zip.ZipEntry(e.getName()));
                out.write(bytes);
                out.closeEntry();
            }
        }
    }

    private static void assertOneErrorLine(CliRun r, String[] args) {
        List<String> lines = r.err().lines().filter(l -> !l.isBlank()).toList();
        assertEquals(1, lines.size(), String.join(" ", args) + "\n" + r.err());
        assertTrue(lines.get(0).startsWith("lass: error: "), lines.get(0));
        assertFalse(r.err().contains("\tat "), "stack trace for " + String.join(" ", args));
    }

}
