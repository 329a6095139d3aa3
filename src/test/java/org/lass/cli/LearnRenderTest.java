package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.zip.ZipFile;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.model.ModelFile;
import org.lass.sampling.LearnBuckets;
import org.lass.testkit.CliRun;

/**
 * {@code render --learn} through the command line: its full-depth buckets are a {@code full}
 * render's, its other buckets an {@code --adaptive} render's with the model it saved, the same
 * bytes with one and two threads, fewer samples than full depth at a bounded error, and a scene of
 * one class rendered with the constant model it implies.
 */
class LearnRenderTest {
    static final String GLASS = LassRenderTest.GLASS;
    static final int W = 96;
    static final int H = 64;
    static final int BUCKET = 16;
    static final double SHARE = 0.25;
    static final String CUTOFF = "0.4";
    static final String[] SMALL = {"-resolution", Integer.toString(W), Integer.toString(H), "-aa", "0", "2", "-filter",
        "gaussian", "-bucket", Integer.toString(BUCKET), "hilbert", "-v", "0"};

    @TempDir
    static Path shared;
    static Path full;
    static CliRun fullRun;
    static Path learned;
    static Path model;
    static CliRun learnRun;

    @TempDir
    Path folder;

    @BeforeAll
    static void renderFullAndLearned() {
        full = shared.resolve("full.png");
        fullRun = MainTest.run(LassRenderTest.concat(new String[] {"render", GLASS, "--policy", "full", "-o",
            full.toString()}, SMALL));
        assertEquals(0, fullRun.code(), fullRun.err());
        learned = shared.resolve("learned.png");
        model = shared.resolve("learned.model");
        // A fixed cutoff: on this small image the held-out quality match prefers the rule (tested below).
        learnRun = MainTest.run(LassRenderTest.concat(new String[] {"render", GLASS, "--learn", "--learn-share",
            Double.toString(SHARE), "--cutoff", CUTOFF, "--save-model", model.toString(), "--reference", full.toString(),
            "-threads", "2", "-o", learned.toString()}, SMALL));
        assertEquals(0, learnRun.code(), learnRun.err());
    }

    @Test
    void fullDepthBucketsAreFullAndTheRestAreTheSavedModelsAdaptiveRender() throws IOException {
        Path adaptive = folder.resolve("adaptive.png");
        CliRun r = MainTest.run(LassRenderTest.concat(new String[] {"render", GLASS, "--adaptive", model.toString(),
            "-o", adaptive.toString()}, SMALL));
        assertEquals(0, r.code(), r.err());
        // The cutoff the render used travels with the model.
        assertTrue(line(learnRun.out(), "policy").endsWith("cutoff " + CUTOFF + ")"), learnRun.out());
        assertTrue(line(r.out(), "policy").endsWith("cutoff " + CUTOFF + ")"), r.out());
        int[] learnedPixels = LassRenderTest.pixels(learned);
        int[] fullPixels = LassRenderTest.pixels(full);
        int[] adaptivePixels = LassRenderTest.pixels(adaptive);
        int bucketsX = (W + BUCKET - 1) / BUCKET;
        boolean[] chosen = LearnBuckets.select(bucketsX, (H + BUCKET - 1) / BUCKET, SHARE);
        int fullPixelsSeen = 0;
        int adaptivePixelsSeen = 0;
        int adaptiveDiffersFromFull = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                int i = x + y * W;
                if (chosen[x / BUCKET + (y / BUCKET) * bucketsX]) {
                    assertEquals(fullPixels[i], learnedPixels[i], "full-depth bucket pixel " + x + "," + y);
                    fullPixelsSeen++;
                } else {
                    assertEquals(adaptivePixels[i], learnedPixels[i], "adaptive bucket pixel " + x + "," + y);
                    adaptivePixelsSeen++;
                    adaptiveDiffersFromFull += adaptivePixels[i] != fullPixels[i] ? 1 : 0;
                }
            }
        }
        assertTrue(fullPixelsSeen > 0 && adaptivePixelsSeen > 0, fullPixelsSeen + " / " + adaptivePixelsSeen);
        // Otherwise the comparison could not tell the two phases apart.
        assertTrue(adaptiveDiffersFromFull > 0, "the learned policy skipped nothing");
    }

    @Test
    void sameImageAndModelWithOneAndTwoThreads() throws IOException {
        Path image = folder.resolve("one-thread.png");
        Path oneThreadModel = folder.resolve("one-thread.model");
        CliRun r = MainTest.run(LassRenderTest.concat(new String[] {"render", GLASS, "--learn", "--learn-share",
            Double.toString(SHARE), "--cutoff", CUTOFF, "--save-model", oneThreadModel.toString(), "-threads", "1", "-o",
            image.toString()}, SMALL));
        assertEquals(0, r.code(), r.err());
        assertArrayEquals(LassRenderTest.pixels(learned), LassRenderTest.pixels(image));
        assertEquals(line(learnRun.out(), "training").replaceAll("^[0-9.]+ s \\([^)]*\\), ", ""),
            line(r.out(), "training").replaceAll("^[0-9.]+ s \\([^)]*\\), ", ""));
        // The classifier and its header are the same bytes (info.json also holds the creation time).
        for (String entry : new String[] {ModelFile.ENTRY_MODEL, ModelFile.ENTRY_HEADER}) {
            assertArrayEquals(entryBytes(model, entry), entryBytes(oneThreadModel, entry), entry);
        }
    }

    @Test
    void fewerSamplesThanFullDepthAtABoundedError() {
        String out = learnRun.out();
        double samples = LassRenderTest.number(out, "grid samples/pixel");
        double fullSamples = LassRenderTest.number(fullRun.out(), "grid samples/pixel");
        double psnr = LassRenderTest.number(out, "PSNR");
        // Measured (REPTree, cutoff 0.4 with spread 0.1): 8.52 of full depth's 20.82 samples per pixel (0.41)
        // at 45.55 dB against it.
        System.out.println("LearnRenderTest measured: " + samples + " of " + fullSamples + " samples/px at " + psnr + " dB");
        assertTrue(samples < 0.5 * fullSamples, "learned " + samples + " vs full " + fullSamples);
        assertTrue(psnr > 44, "PSNR " + psnr);
        assertTrue(line(out, "full-depth buckets").startsWith("6 of 24 (share 0.25)"), out);
        assertTrue(line(out, "adaptive buckets").startsWith("18,"), out);
        assertTrue(line(out, "training").contains("REPTree -M 20"), out);
    }

    @Test
    void whenTheModelIsNotCheaperTheRestRendersWithSunflowsRule() throws IOException {
        Path matched = folder.resolve("matched.png");
        CliRun r = MainTest.run(LassRenderTest.concat(new String[] {"render", GLASS, "--learn", "--learn-share",
            Double.toString(SHARE), "-o", matched.toString()}, SMALL));
        assertEquals(0, r.code(), r.err());
        // Measured: on the 3 held-out buckets the model reaches the rule's error at no cutoff.
        assertTrue(line(r.out(), "quality match").contains("on 3 held-out full-depth buckets"), r.out());
        assertTrue(line(r.out(), "policy").contains("Sunflow's contrast rule"), r.out());
        assertTrue(line(r.out(), "note").contains("the other buckets render with the rule"), r.out());
        Path contrast = folder.resolve("contrast.png");
        CliRun c = MainTest.run(LassRenderTest.concat(new String[] {"render", GLASS, "--policy", "contrast", "-o",
            contrast.toString()}, SMALL));
        assertEquals(0, c.code(), c.err());
        assertFullDepthBucketsThenTheRest(matched, contrast);
    }

    @Test
    void matchSetsASavedModelsCutoffInTheRender() throws IOException {
        // A model made elsewhere (here: the one learned above at cutoff 0.4), its cutoff matched on a share of full-depth
        // buckets of this render: those equal full depth, the rest equal --adaptive with the re-matched model.
        Path matched = folder.resolve("matched.png");
        Path rematched = folder.resolve("rematched.model");
        CliRun r = MainTest.run(LassRenderTest.concat(new String[] {"render", GLASS, "--adaptive", model.toString(),
            "--match", "--learn-share", Double.toString(SHARE), "--save-model", rematched.toString(), "-o",
            matched.toString()}, SMALL));
        assertEquals(0, r.code(), r.err());
        assertTrue(line(r.out(), "quality match").contains("on 6 held-out full-depth buckets"), r.out());
        assertFalse(r.out().contains("training:"), r.out());
        Path again = folder.resolve("again.png");
        CliRun a = MainTest.run(LassRenderTest.concat(new String[] {"render", GLASS, "--adaptive",
            rematched.toString(), "-o", again.toString()}, SMALL));
        assertEquals(0, a.code(), a.err());
        String cutoff = line(r.out(), "quality match").replaceAll("^cutoff ([0-9.]+) .*", "$1");
        assertTrue(line(a.out(), "policy").endsWith("cutoff " + cutoff + ")"), a.out() + "\n" + r.out());
        assertFullDepthBucketsThenTheRest(matched, again);
        // --match is an --adaptive option and sets the cutoff itself.
        assertEquals(2, MainTest.run(LassRenderTest.concat(new String[] {"render", GLASS, "--match"}, SMALL)).code());
        assertEquals(2, MainTest.run(LassRenderTest.concat(new String[] {"render", GLASS, "--adaptive", model.toString(),
            "--match", "--cutoff", "0.5"}, SMALL)).code());
    }

    /** The first phase's buckets of {@code image} equal the full-depth render, the others {@code rest}'s. */
    private static void assertFullDepthBucketsThenTheRest(Path image, Path rest) throws IOException {
        int[] mine = LassRenderTest.pixels(image);
        int[] others = LassRenderTest.pixels(rest);
        int[] fullPixels = LassRenderTest.pixels(full);
        int bucketsX = (W + BUCKET - 1) / BUCKET;
        boolean[] chosen = LearnBuckets.select(bucketsX, (H + BUCKET - 1) / BUCKET, SHARE);
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                int i = x + y * W;
                int[] expected = chosen[x / BUCKET + (y / BUCKET) * bucketsX] ? fullPixels : others;
                assertEquals(expected[i], mine[i], "pixel " + x + "," + y);
            }
        }
    }

    @Test
    void aSceneOfOneClassRendersWithTheNeverRefineModel() throws IOException {
        String empty = MainTest.PROJECT.resolve("scenes/hard/empty.sc").toString();
        Path image = folder.resolve("empty.png");
        Path saved = folder.resolve("empty.model");
        CliRun r = MainTest.run(LassRenderTest.concat(new String[] {"render", empty, "--learn", "--learn-share",
            "0.5", "--save-model", saved.toString(), "-o", image.toString()}, SMALL));
        assertEquals(0, r.code(), r.err());
        assertTrue(line(r.out(), "note").contains("never refines"), r.out());
        // The adaptive buckets take one sample per pixel corner and nothing more.
        assertTrue(line(r.out(), "policy").contains("constant"), r.out());
        assertTrue(ModelFile.load(saved).classifier() instanceof org.lass.model.ConstantClassifier);
    }

    static String line(String text, String label) {
        for (String l : text.split("\n")) {
            if (l.startsWith(label + ":")) {
                return l.substring(label.length() + 1).trim();
            }
        }
        throw new AssertionError("no '" + label + "' line in:\n" + text);
    }

    static byte[] entryBytes(Path zip, String entry) throws IOException {
        try (ZipFile file = new ZipFile(zip.toFile())) {
            return file.getInputStream(file.getEntry(entry)).readAllBytes();
        }
    }
}
