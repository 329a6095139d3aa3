package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.zip.ZipFile;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.learning.LearnPatches;
import org.lass.model.ModelFile;
import org.lass.sampling.Patch;
import org.lass.sampling.Policies;
import org.lass.sampling.SamplerSettings;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;

/**
 * {@code render --learn} as a typed job ({@link PolicyChoice.Learn}): its full-depth patches are a {@code full}
 * render's, its pixels away from them an {@code --adaptive} render's with the model it saved, the same
 * bytes with one and two threads, fewer samples than full depth at a bounded error, and a scene of
 * one class rendered with the constant model it implies.
 */
class LearnRenderTest {
    static final RenderJob GLASS = Jobs.of("glass.sc");
    static final int W = 96;
    static final int H = 64;
    static final int BUCKET = 16;
    static final double SHARE = 0.25;
    static final double CUTOFF = 0.4;
    static final ImageSettings SMALL = Jobs.image(W, H, 0, 2).withFilter("gaussian").withBucket(BUCKET, "hilbert");

    @TempDir
    static Path shared;
    static Path full;
    static JobRun fullRun;
    static Path learned;
    static Path model;
    static JobRun learnRun;

    @TempDir
    Path folder;

    @BeforeAll
    static void renderFullAndLearned() {
        full = shared.resolve("full.png");
        fullRun = render(GLASS.withPolicy(Jobs.policy(Policies.FULL)), full);
        learned = shared.resolve("learned.png");
        model = shared.resolve("learned.model");
        // A fixed cutoff: on this small image the held-out quality match prefers the rule (tested below).
        learnRun = JobRun.of(GLASS.withImage(SMALL.withThreads(2)).withPolicy(new PolicyChoice.Learn(CUTOFF, SHARE, null))
            .withOutputs(new Outputs(learned, null, full, model, null)));
    }

    /** {@code job} at {@link #SMALL}'s settings, writing {@code image}. */
    static JobRun render(RenderJob job, Path image) {
        return JobRun.of(job.withImage(SMALL).withOutputs(Jobs.writing(image)));
    }

    static int[] pixels(Path png) throws IOException {
        java.awt.image.BufferedImage image = javax.imageio.ImageIO.read(png.toFile());
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    @Test
    void fullDepthPatchesAreFullAndTheRestIsTheSavedModelsAdaptiveRender() throws IOException {
        Path adaptive = folder.resolve("adaptive.png");
        JobRun r = render(GLASS.withPolicy(new PolicyChoice.Learned(model, null, null)), adaptive);
        // The cutoff the render used travels with the model.
        assertEquals(RenderResult.Outcome.LEARNED, learnRun.session().learning().outcome());
        assertEquals(CUTOFF, learnRun.session().cutoff());
        assertNotNull(r.session().model(), r.result().toString());
        assertEquals(CUTOFF, r.session().cutoff());
        int adaptiveDiffersFromFull = assertPatchesFullThenTheRest(learned, adaptive);
        // Otherwise the comparison could not tell the two phases apart.
        assertTrue(adaptiveDiffersFromFull > 0, "the learned policy skipped nothing");
    }

    @Test
    void sameImageAndModelWithOneAndTwoThreads() throws IOException {
        Path image = folder.resolve("one-thread.png");
        Path oneThreadModel = folder.resolve("one-thread.model");
        JobRun r = JobRun.of(GLASS.withImage(SMALL.withThreads(1)).withPolicy(new PolicyChoice.Learn(CUTOFF, SHARE, null))
            .withOutputs(new Outputs(image, null, null, oneThreadModel, null)));
        assertArrayEquals(pixels(learned), pixels(image));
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
        String out = learnRun.result().toString();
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
    void whenLearningWouldNotPayTheBucketsRenderWithSunflowsRuleAtOnce() throws Exception {
        // The default share on an image this small: the probe's possible saving (a few thousand samples) cannot pay
        // for training, so the render traces the probe alone and renders every bucket with the rule.
        Path ruled = folder.resolve("ruled.png");
        JobRun r = render(GLASS.withPolicy(new PolicyChoice.Learn(null, null, null)), ruled);
        RenderResult.Learning probed = r.session().learning();
        assertEquals(RenderResult.Outcome.RULE_BY_PROBE, probed.outcome(), r.result().toString());
        assertTrue(probed.budget().fallsBack() && !probed.budget().given(), r.result().toString());
        // The probe stops after its first patches when they plainly cannot pay, else after all of them.
        int probe = probed.patches().count();
        assertTrue(probe == org.lass.learning.LearnBudget.EARLY_PROBE || probe == org.lass.learning.LearnBudget.PROBE,
            r.result().toString());
        assertNull(probed.training(), r.result().toString());
        Path contrast = folder.resolve("contrast.png");
        JobRun c = render(GLASS.withPolicy(Jobs.policy(Policies.CONTRAST)), contrast);
        assertPatchesFullThenTheRest(ruled, contrast, LearnPatches.spreadOrder(patches(LearnPatches.defaultCount(W, H)))
            .subList(0, probe));
        // The probe's full-depth patches beyond the rule cost about 2 samples a pixel here, no more.
        double rule = c.session().gridSamplesPerPixel();
        double mine = r.session().gridSamplesPerPixel();
        assertTrue(mine > rule && mine < rule + 2.5, mine + " vs the rule's " + rule);
        // A match without training falls back the same way; it costs less than training, so its probe may go on
        // longer: the rule's pixels beyond its own probe's patches. (A model saved without a cutoff: one saved with
        // its cutoff is paid for, and the probe checks that cutoff instead, MatchSavedCutoffTest.)
        Path uncut = folder.resolve("uncut.model");
        org.lass.model.ModelFile saved = org.lass.model.ModelFile.load(model);
        org.lass.model.ModelFile.of(saved.classifier(), saved.header(), saved.info().toBuilder().cutoff(null).build())
            .save(uncut);
        Path matched = folder.resolve("ruled-match.png");
        JobRun m = render(GLASS.withPolicy(new PolicyChoice.Match(uncut, null, null)), matched);
        assertEquals(RenderResult.Outcome.RULE_BY_PROBE, m.session().learning().outcome(), m.result().toString());
        int matchProbe = m.session().learning().patches().count();
        assertPatchesFullThenTheRest(matched, contrast, LearnPatches.spreadOrder(patches(LearnPatches.defaultCount(W,
            H))).subList(0, matchProbe));
    }

    @Test
    void anImageWithNoRoomForAPatchRendersWithTheRule() throws IOException {
        RenderJob tiny = GLASS.withImage(Jobs.image(12, 10, 0, 2));
        Path image = folder.resolve("tiny.png");
        JobRun r = JobRun.of(tiny.withPolicy(new PolicyChoice.Learn(null, null, null)).withOutputs(Jobs.writing(image)));
        assertEquals(RenderResult.Outcome.RULE_BY_PROBE, r.session().learning().outcome(), r.result().toString());
        Path contrast = folder.resolve("tiny-contrast.png");
        JobRun.of(tiny.withPolicy(Jobs.policy(Policies.CONTRAST)).withOutputs(Jobs.writing(contrast))).result();
        assertArrayEquals(pixels(contrast), pixels(image));
    }

    @Test
    void matchSetsASavedModelsCutoffInTheRender() throws IOException {
        // A model made elsewhere (here: the one learned above at cutoff 0.4), its cutoff matched on full-depth patches of
        // this render: those equal full depth, the pixels away from them --adaptive with the re-matched model.
        Path matched = folder.resolve("matched.png");
        Path rematched = folder.resolve("rematched.model");
        JobRun r = JobRun.of(GLASS.withImage(SMALL).withPolicy(new PolicyChoice.Match(model, SHARE, null))
            .withOutputs(new Outputs(matched, null, null, rematched, null)));
        RenderResult.Learning matching = r.session().learning();
        assertNotNull(matching.match(), r.result().toString());
        assertTrue(matching.match().heldOut(), r.result().toString());
        assertEquals(24, matching.matchPatches(), r.result().toString());
        assertNull(matching.training(), r.result().toString());
        Path again = folder.resolve("again.png");
        JobRun a = render(GLASS.withPolicy(new PolicyChoice.Learned(rematched, null, null)), again);
        assertEquals(matching.match().cutoff(), a.session().cutoff(), 1e-12, a.result().toString() + "\n" + r.result().toString());
        assertNotNull(a.session().model(), a.result().toString());
        assertPatchesFullThenTheRest(matched, again);
        // --match sets the cutoff itself: a match has no cutoff to give, and one learned policy takes a cutoff or a
        // match, not both (--match without --adaptive, --match beside --cutoff: usage errors of the flags, MainTest).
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
        int[] mine = pixels(image);
        int[] others = pixels(rest);
        int[] fullPixels = pixels(full);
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
        Path image = folder.resolve("empty.png");
        Path saved = folder.resolve("empty.model");
        JobRun r = JobRun.of(Jobs.of("hard/empty.sc").withImage(SMALL).withPolicy(new PolicyChoice.Learn(null, 0.5, null))
            .withOutputs(new Outputs(image, null, null, saved, null)));
        assertTrue(r.session().learning().training().constantNote().contains("never refines"), r.result().toString());
        // The adaptive buckets take one sample per pixel corner and nothing more.
        assertTrue(r.session().model().contains("constant"), r.result().toString());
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
        JobRun flat = learnAt128x72("flat_room");
        RenderResult.Learning lost = flat.session().learning();
        assertEquals(RenderResult.Outcome.RULE_BY_MATCH, lost.outcome(), flat.result().toString());
        assertTrue(lost.match().early(), flat.result().toString());
        assertTrue(!lost.match().reached() || lost.match().sampleRatio() >= 1.25, flat.result().toString());
        assertEquals(0.5, lost.match().confidence(), flat.result().toString());
        assertEquals(Math.round(lost.budget().patches() / 3.0), lost.patches().count(), flat.result().toString());
        assertNotNull(lost.training(), flat.result().toString());
        // The summary's note that says so: SummaryTextTest.
        JobRun gumbo = learnAt128x72("gumbo_teapot");
        RenderResult.Learning won = gumbo.session().learning();
        assertEquals(RenderResult.Outcome.LEARNED, won.outcome(), gumbo.result().toString());
        assertTrue(!won.match().early(), gumbo.result().toString());
        assertEquals(won.budget().patches(), won.patches().count(), gumbo.result().toString());
    }

    /** {@code render scenes/NAME.sc --learn} at 128x72 with a fifth of the pixels in patches, into the test's folder. */
    private JobRun learnAt128x72(String name) {
        return JobRun.of(Jobs.of(name + ".sc").withImage(Jobs.image(128, 72, 0, 2).withThreads(2))
            .withPolicy(new PolicyChoice.Learn(null, 0.2, null)).withOutputs(Jobs.writing(folder.resolve(name + ".png"))));
    }
}
