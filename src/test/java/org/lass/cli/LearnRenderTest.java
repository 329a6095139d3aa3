package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.lass.testkit.Args.concat;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.zip.ZipFile;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.learning.LearnPatches;
import org.lass.model.ModelFile;
import org.lass.render.RenderResult;
import org.lass.sampling.Patch;
import org.lass.sampling.SamplerSettings;

/**
 * {@code render --learn} through the command line: its full-depth patches are a {@code full}
 * render's, its pixels away from them an {@code --adaptive} render's with the model it saved, the same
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
        fullRun = MainTest.run(concat(new String[] {"render", GLASS, "--policy", "full", "-o",
            full.toString()}, SMALL));
        assertEquals(0, fullRun.code(), fullRun.err());
        learned = shared.resolve("learned.png");
        model = shared.resolve("learned.model");
        // A fixed cutoff: on this small image the held-out quality match prefers the rule (tested below).
        learnRun = MainTest.run(concat(new String[] {"render", GLASS, "--learn", "--learn-share",
            Double.toString(SHARE), "--cutoff", CUTOFF, "--save-model", model.toString(), "--reference", full.toString(),
            "-threads", "2", "-o", learned.toString()}, SMALL));
        assertEquals(0, learnRun.code(), learnRun.err());
    }

    @Test
    void fullDepthPatchesAreFullAndTheRestIsTheSavedModelsAdaptiveRender() throws IOException {
        Path adaptive = folder.resolve("adaptive.png");
        CliRun r = MainTest.run(concat(new String[] {"render", GLASS, "--adaptive", model.toString(),
            "-o", adaptive.toString()}, SMALL));
        assertEquals(0, r.code(), r.err());
        // The cutoff the render used travels with the model.
        assertEquals(RenderResult.Outcome.LEARNED, learnRun.session().learning().outcome());
        assertEquals(Double.parseDouble(CUTOFF), learnRun.session().cutoff());
        assertNotNull(r.session().model(), r.out());
        assertEquals(Double.parseDouble(CUTOFF), r.session().cutoff());
        int adaptiveDiffersFromFull = assertPatchesFullThenTheRest(learned, adaptive);
        // Otherwise the comparison could not tell the two phases apart.
        assertTrue(adaptiveDiffersFromFull > 0, "the learned policy skipped nothing");
    }

    @Test
    void sameImageAndModelWithOneAndTwoThreads() throws IOException {
        Path image = folder.resolve("one-thread.png");
        Path oneThreadModel = folder.resolve("one-thread.model");
        CliRun r = MainTest.run(concat(new String[] {"render", GLASS, "--learn", "--learn-share",
            Double.toString(SHARE), "--cutoff", CUTOFF, "--save-model", oneThreadModel.toString(), "-threads", "1", "-o",
            image.toString()}, SMALL));
        assertEquals(0, r.code(), r.err());
        assertArrayEquals(LassRenderTest.pixels(learned), LassRenderTest.pixels(image));
        // The same training but for its times: classifier and instances.
        RenderResult.Training two = learnRun.session().learning().training();
        RenderResult.Training one = r.session().learning().training();
        assertEquals(List.of(two.classifier(), two.instancesUsed(), two.instances(), two.refine()),
            List.of(one.classifier(), one.instancesUsed(), one.instances(), one.refine()));
        // The classifier and its header are the same bytes (info.json also holds the creation time).
        for (String entry : new String[] {ModelFile.ENTRY_MODEL, ModelFile.ENTRY_HEADER}) {
            assertArrayEquals(entryBytes(model, entry), entryBytes(oneThreadModel, entry), entry);
        }
    }

    @Test
    void fewerSamplesThanFullDepthAtABoundedError() {
        String out = learnRun.out();
        double samples = learnRun.session().gridSamplesPerPixel();
        double fullSamples = fullRun.session().gridSamplesPerPixel();
        double psnr = learnRun.error().psnr();
        // Measured (REPTree, cutoff 0.4 with spread 0.1, a quarter of the pixels in full-depth patches): 10.69 of full
        // depth's 20.82 samples per pixel (0.51) at 47.53 dB against it; bounds 0.6 (15% over) and 44 dB.
        System.out.println("LearnRenderTest measured: " + samples + " of " + fullSamples + " samples/px at " + psnr + " dB");
        assertTrue(samples < 0.6 * fullSamples, "learned " + samples + " vs full " + fullSamples);
        assertTrue(psnr > 44, "PSNR " + psnr);
        RenderResult.Learning learning = learnRun.session().learning();
        assertEquals(patches().size(), learning.patches().count(), out);
        assertEquals(LearnPatches.SIDE, learning.patches().side());
        assertEquals(0.25, learning.patches().imageShare(), 1e-9, out);
        assertEquals(24, learning.buckets().count(), out);
        assertTrue(learning.training().classifier().contains("REPTree -M 20"), out);
    }

    @Test
    void whenLearningWouldNotPayTheBucketsRenderWithSunflowsRuleAtOnce() throws IOException {
        // The default share on an image this small: the probe's possible saving (a few thousand samples) cannot pay
        // for training, so the render traces the probe alone and renders every bucket with the rule.
        Path ruled = folder.resolve("ruled.png");
        CliRun r = MainTest.run(concat(new String[] {"render", GLASS, "--learn", "-o",
            ruled.toString()}, SMALL));
        assertEquals(0, r.code(), r.err());
        RenderResult.Learning probed = r.session().learning();
        assertEquals(RenderResult.Outcome.RULE_BY_PROBE, probed.outcome(), r.out());
        assertTrue(probed.budget().fallsBack() && !probed.budget().given(), r.out());
        // The probe stops after its first patches when they plainly cannot pay, else after all of them.
        int probe = probed.patches().count();
        assertTrue(probe == org.lass.learning.LearnBudget.EARLY_PROBE || probe == org.lass.learning.LearnBudget.PROBE,
            r.out());
        assertNull(probed.training(), r.out());
        Path contrast = folder.resolve("contrast.png");
        CliRun c = MainTest.run(concat(new String[] {"render", GLASS, "--policy", "contrast", "-o",
            contrast.toString()}, SMALL));
        assertEquals(0, c.code(), c.err());
        assertPatchesFullThenTheRest(ruled, contrast, LearnPatches.spreadOrder(patches(LearnPatches.defaultCount(W, H)))
            .subList(0, probe));
        // The probe's full-depth patches beyond the rule cost about 2 samples a pixel here, no more.
        double rule = c.session().gridSamplesPerPixel();
        double mine = r.session().gridSamplesPerPixel();
        assertTrue(mine > rule && mine < rule + 2.5, mine + " vs the rule's " + rule);
        // A match without training falls back the same way; it costs less than training, so its probe may go on
        // longer: the rule's pixels beyond its own probe's patches.
        Path matched = folder.resolve("ruled-match.png");
        CliRun m = MainTest.run(concat(new String[] {"render", GLASS, "--adaptive", model.toString(),
            "--match", "-o", matched.toString()}, SMALL));
        assertEquals(0, m.code(), m.err());
        assertEquals(RenderResult.Outcome.RULE_BY_PROBE, m.session().learning().outcome(), m.out());
        int matchProbe = m.session().learning().patches().count();
        assertPatchesFullThenTheRest(matched, contrast, LearnPatches.spreadOrder(patches(LearnPatches.defaultCount(W,
            H))).subList(0, matchProbe));
    }

    @Test
    void anImageWithNoRoomForAPatchRendersWithTheRule() throws IOException {
        String[] tiny = {"-resolution", "12", "10", "-aa", "0", "2", "-v", "0"};
        Path image = folder.resolve("tiny.png");
        CliRun r = MainTest.run(concat(new String[] {"render", GLASS, "--learn", "-o", image.toString()},
            tiny));
        assertEquals(0, r.code(), r.err());
        assertEquals(RenderResult.Outcome.RULE_BY_PROBE, r.session().learning().outcome(), r.out());
        Path contrast = folder.resolve("tiny-contrast.png");
        CliRun c = MainTest.run(concat(new String[] {"render", GLASS, "--policy", "contrast", "-o",
            contrast.toString()}, tiny));
        assertEquals(0, c.code(), c.err());
        assertArrayEquals(LassRenderTest.pixels(contrast), LassRenderTest.pixels(image));
    }

    @Test
    void matchSetsASavedModelsCutoffInTheRender() throws IOException {
        // A model made elsewhere (here: the one learned above at cutoff 0.4), its cutoff matched on full-depth patches of
        // this render: those equal full depth, the pixels away from them --adaptive with the re-matched model.
        Path matched = folder.resolve("matched.png");
        Path rematched = folder.resolve("rematched.model");
        CliRun r = MainTest.run(concat(new String[] {"render", GLASS, "--adaptive", model.toString(),
            "--match", "--learn-share", Double.toString(SHARE), "--save-model", rematched.toString(), "-o",
            matched.toString()}, SMALL));
        assertEquals(0, r.code(), r.err());
        RenderResult.Learning matching = r.session().learning();
        assertNotNull(matching.match(), r.out());
        assertTrue(matching.match().heldOut(), r.out());
        assertEquals(24, matching.matchPatches(), r.out());
        assertNull(matching.training(), r.out());
        Path again = folder.resolve("again.png");
        CliRun a = MainTest.run(concat(new String[] {"render", GLASS, "--adaptive",
            rematched.toString(), "-o", again.toString()}, SMALL));
        assertEquals(0, a.code(), a.err());
        assertEquals(matching.match().cutoff(), a.session().cutoff(), 1e-12, a.out() + "\n" + r.out());
        assertNotNull(a.session().model(), a.out());
        assertPatchesFullThenTheRest(matched, again);
        // --match is an --adaptive option and sets the cutoff itself.
        assertEquals(2, MainTest.run(concat(new String[] {"render", GLASS, "--match"}, SMALL)).code());
        assertEquals(2, MainTest.run(concat(new String[] {"render", GLASS, "--adaptive", model.toString(),
            "--match", "--cutoff", "0.5"}, SMALL)).code());
    }

    /** The patches {@code --learn-share SHARE} traces in {@link #SMALL}'s image. */
    static List<Patch> patches() {
        return patches(LearnPatches.count(W, H, SHARE));
    }

    /** The patches of a learning render of {@link #SMALL}'s image that asks for {@code count}. */
    static List<Patch> patches(int count) {
        org.sunflow.core.Options options = new org.sunflow.core.Options();
        options.addInteger("aa.min", 0);
        options.addInteger("aa.max", 2);
        options.addString("filter", "gaussian");
        options.addInteger("bucket.size", BUCKET);
        return LearnPatches.choose(new SamplerSettings(options, W, H), count);
    }

    /**
     * The patches' pixels of {@code image} equal the full-depth render's; pixels further than 3
     * from every patch equal {@code rest}'s (a patch's full-depth points reach 1 pixel beyond it,
     * the gaussian's footprint 1.5 pixels beyond a pixel's centre).
     * Returns how many of the latter differ from full depth.
     */
    private static int assertPatchesFullThenTheRest(Path image, Path rest) throws IOException {
        List<Patch> patches = patches();
        assertTrue(patches.size() >= 20, patches.size() + " patches");
        return assertPatchesFullThenTheRest(image, rest, patches);
    }

    private static int assertPatchesFullThenTheRest(Path image, Path rest, List<Patch> patches)
            throws IOException {
        int[] mine = LassRenderTest.pixels(image);
        int[] others = LassRenderTest.pixels(rest);
        int[] fullPixels = LassRenderTest.pixels(full);
        int inPatches = 0;
        int away = 0;
        int differ = 0;
        for (int y = 0; y < H; y++) {
            for (int x = 0; x < W; x++) {
                int i = x + y * W;
                int distance = Integer.MAX_VALUE;
                for (Patch p : patches) {
                    distance = Math.min(distance, p.distance(x, y));
                }
                if (distance == 0) {
                    assertEquals(fullPixels[i], mine[i], "patch pixel " + x + "," + y);
                    inPatches++;
                } else if (distance > 3) {
                    assertEquals(others[i], mine[i], "pixel " + x + "," + y + " at " + distance + " from a patch");
                    away++;
                    differ += others[i] != fullPixels[i] ? 1 : 0;
                }
            }
        }
        assertEquals(patches.size() * 64, inPatches);
        assertTrue(away > W * H / 8, away + " pixels away from the patches");
        return differ;
    }

    @Test
    void aSceneOfOneClassRendersWithTheNeverRefineModel() throws IOException {
        String empty = MainTest.PROJECT.resolve("scenes/hard/empty.sc").toString();
        Path image = folder.resolve("empty.png");
        Path saved = folder.resolve("empty.model");
        CliRun r = MainTest.run(concat(new String[] {"render", empty, "--learn", "--learn-share",
            "0.5", "--save-model", saved.toString(), "-o", image.toString()}, SMALL));
        assertEquals(0, r.code(), r.err());
        assertTrue(r.session().learning().training().constantNote().contains("never refines"), r.out());
        // The adaptive buckets take one sample per pixel corner and nothing more.
        assertTrue(r.session().model().contains("constant"), r.out());
        assertTrue(ModelFile.load(saved).classifier() instanceof org.lass.model.ConstantClassifier);
    }

    static byte[] entryBytes(Path zip, String entry) throws IOException {
        try (ZipFile file = new ZipFile(zip.toFile())) {
            return file.getInputStream(file.getEntry(entry)).readAllBytes();
        }
    }

    /**
     * A model of the first third of the patches that plainly cannot win stops the learning there:
     * on flat_room (measured: at no cutoff does it reach the rule's error on the held-out patches)
     * the render traces a third of the patches, trains once, and the rule renders the buckets; on
     * gumbo_teapot the same check lets the learning go on to every patch.
     */
    @Test
    void aModelThatPlainlyLosesOnTheFirstPatchesStopsTheLearningThere() throws IOException {
        CliRun flat = learnAt128x72("flat_room");
        assertEquals(0, flat.code(), flat.err());
        RenderResult.Learning lost = flat.session().learning();
        assertEquals(RenderResult.Outcome.RULE_BY_MATCH, lost.outcome(), flat.out());
        assertTrue(lost.match().early(), flat.out());
        assertTrue(!lost.match().reached() || lost.match().sampleRatio() >= 1.25, flat.out());
        assertEquals(0.5, lost.match().confidence(), flat.out());
        assertEquals(Math.round(lost.budget().patches() / 3.0), lost.patches().count(), flat.out());
        assertNotNull(lost.training(), flat.out());
        assertTrue(flat.out().contains("the other patches are not traced"), flat.out());
        CliRun gumbo = learnAt128x72("gumbo_teapot");
        assertEquals(0, gumbo.code(), gumbo.err());
        RenderResult.Learning won = gumbo.session().learning();
        assertEquals(RenderResult.Outcome.LEARNED, won.outcome(), gumbo.out());
        assertTrue(!won.match().early(), gumbo.out());
        assertEquals(won.budget().patches(), won.patches().count(), gumbo.out());
    }

    /** {@code render scenes/NAME.sc --learn} at 128x72 with a fifth of the pixels in patches, into the test's folder. */
    private CliRun learnAt128x72(String name) {
        return MainTest.run("render", MainTest.PROJECT.resolve("scenes/" + name + ".sc").toString(), "-o",
            folder.resolve(name + ".png").toString(), "-resolution", "128", "72", "-aa", "0", "2", "-threads", "2",
            "-v", "0", "--learn", "--learn-share", "0.2");
    }
}
