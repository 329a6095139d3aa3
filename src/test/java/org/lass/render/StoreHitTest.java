package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.learning.LearnBudget;
import org.lass.learning.StoredCutoff;
import org.lass.model.ModelFile;
import org.lass.sampling.Policies;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.testkit.ProjectDir;

/**
 * A second invocation from the model store pays its aim, not new references (issue 32): at the
 * default share a hit traces only the probe's full-depth patches, checks the stored cutoff on them
 * ({@code learning.StoredCutoff}) and, when they confirm it, renders at it with no match and no
 * other patch, within {@code --learn}'s promise on another camera of the set; a stored cutoff the
 * probe shows plainly off is not rendered with; an entry whose sidecar does not say its learning
 * rendered with its model is matched as before; the image does not depend on the threads. Read
 * from the typed results, at 160x90 (the probe's 8 patches are 3.6% of it).
 */
class StoreHitTest {
    static final Path TEAPOT = ProjectDir.resolve("scenes/gumbo_teapot.sc");
    static final Path SIDE = ProjectDir.resolve("scenes/gumbo_view_side.sc");
    static final ImageSettings SMALL = Jobs.quiet().withThreads(2).withAntiAliasing(0, 2).withResolution(160, 90);

    @TempDir
    static Path folder;
    /** The store the first invocation filled, copied per test that changes it. */
    static Path store;
    static RenderResult.Stored first;

    /** The first invocation: gumbo_teapot learns (its share traced whole) and stores its model. */
    @BeforeAll
    static void firstInvocation() {
        store = folder.resolve("store");
        first = JobRun.of(learning(TEAPOT, SMALL, store, 0.3)).session().stored();
        assertTrue(first.written(), "the first invocation stored its model");
        assertEquals(RenderResult.Outcome.LEARNED.name(), first.outcome(), "and rendered with it");
    }

    /** {@code --learn [--learn-share S] --store DIR} of {@code scene}. */
    private static RenderJob learning(Path scene, ImageSettings image, Path dir, Double share) {
        return RenderJob.of(scene).withImage(image).withPolicy(new PolicyChoice.Learn(null, share, null))
            .withOutputs(Outputs.NONE.withStore(dir));
    }

    /** A copy of the filled store in {@code name}, for a test that changes its entry. */
    private static Path copyOfStore(String name) throws Exception {
        Path copy = folder.resolve(name);
        Files.createDirectories(copy);
        try (var files = Files.list(store)) {
            for (Path f : files.toList()) {
                Files.copy(f, copy.resolve(f.getFileName()));
            }
        }
        return copy;
    }

    @Test
    void aHitWhoseProbeConfirmsTheStoredCutoffTracesNoOtherPatchAndKeepsThePromiseOnAnotherCamera() throws Exception {
        Path reference = folder.resolve("side-full.png");
        JobRun.of(RenderJob.of(SIDE).withImage(SMALL).withPolicy(Jobs.policy(Policies.FULL))
            .withOutputs(Jobs.writing(reference)));
        JobRun hit = JobRun.of(learning(SIDE, SMALL, store, null)
            .withOutputs(Outputs.NONE.withStore(store).withReference(reference)));
        RenderResult.Stored s = hit.session().stored();
        assertTrue(s.hit());
        RenderResult.CutoffCheck check = s.check();
        assertNotNull(check, "a hit at the default share checks the stored cutoff");
        assertTrue(check.kept(), "the cutoff matched on the teapot view holds on the side view's probe: " + check);
        assertEquals(LearnBudget.PROBE, check.patches());
        ModelFile stored = ModelFile.load(Path.of(s.entry()));
        assertEquals(stored.labels().cutoff(), check.cutoff());
        assertEquals(check.cutoff(), hit.session().cutoff(), "the buckets render at the stored cutoff");

        RenderResult.Learning l = hit.session().learning();
        assertEquals(RenderResult.Outcome.LEARNED, l.outcome());
        assertEquals(LearnBudget.PROBE, l.patches().count(), "the probe's patches only");
        assertNull(l.training(), "nothing trained");
        assertNull(l.match(), "no match: the probe confirmed the cutoff");

        // --learn's promise on the whole image: never more than 0.5 dB under the rule at its contrast.
        JobRun rule = JobRun.of(RenderJob.of(SIDE).withImage(SMALL).withPolicy(Jobs.policy(Policies.CONTRAST))
            .withOutputs(Outputs.NONE.withReference(reference)));
        double psnr = hit.error().psnr();
        double rulePsnr = rule.error().psnr();
        assertTrue(psnr >= rulePsnr - StoredCutoff.PROMISE_DB, psnr + " dB against the rule's " + rulePsnr);
        // What the hit saves is the match's patches: its samples stay below the rule's here (0.89x measured).
        assertTrue(hit.result().samples().primarySamplesPerPixel() < rule.result().samples().primarySamplesPerPixel(),
            hit.result().samples() + " against " + rule.result().samples());
    }

    @Test
    void aStoredCutoffTheProbeShowsPlainlyOffIsNotRenderedWith() throws Exception {
        Path dir = copyOfStore("off");
        Path entry = Path.of(first.entry().replace(store.toString(), dir.toString()));
        ModelFile m = ModelFile.load(entry);
        // P(refine) >= 1 almost never holds: this cutoff leaves nearly every node unrefined.
        ModelFile.of(m.classifier(), m.header(), m.info().toBuilder().cutoff(1.0).build()).save(entry);
        JobRun hit = JobRun.of(learning(SIDE, SMALL, dir, null));
        RenderResult.CutoffCheck check = hit.session().stored().check();
        assertNotNull(check);
        assertFalse(check.kept(), check.toString());
        assertTrue(check.lowerRatio() > 1, "its error plainly above the rule's on the probe: " + check);
        RenderResult.Learning l = hit.session().learning();
        // Then the probe's budget decides as without a store: more patches and a match, or the rule.
        assertTrue(l.match() != null || l.outcome() == RenderResult.Outcome.RULE_BY_PROBE, l.toString());
        assertTrue(hit.session().cutoff() != 1.0 || l.outcome() != RenderResult.Outcome.LEARNED,
            "the buckets do not render at the cutoff the probe refused");
    }

    @Test
    void anEntryWithoutItsLearningsOutcomeIsMatchedAsBefore() throws Exception {
        Path dir = copyOfStore("no-sidecar");
        Files.delete(Path.of(first.entry().replace(store.toString(), dir.toString())
            .replace(ModelStore.MODEL_SUFFIX, ModelStore.SIDECAR_SUFFIX)));
        JobRun hit = JobRun.of(learning(SIDE, SMALL, dir, null));
        RenderResult.Stored s = hit.session().stored();
        assertTrue(s.hit());
        assertNull(s.outcome());
        assertNull(s.check(), "no check: nothing says the stored cutoff won its match");
    }

    @Test
    void aConfirmedHitRendersTheSameBytesWithOneAndTwoThreads() throws Exception {
        byte[][] images = new byte[2][];
        long[] rays = new long[2];
        for (int t = 1; t <= 2; t++) {
            Path out = folder.resolve("side-" + t + ".png");
            JobRun hit = JobRun.of(learning(SIDE, SMALL.withThreads(t), store, null)
                .withOutputs(Outputs.NONE.withStore(store).withImage(out)));
            assertTrue(hit.session().stored().check().kept());
            images[t - 1] = Files.readAllBytes(out);
            rays[t - 1] = hit.result().samples().eyeRays();
        }
        assertArrayEquals(images[0], images[1]);
        assertEquals(rays[0], rays[1]);
    }

    @Test
    void onATinyImageTheFirstTwoProbePatchesStopAHitWhoseRestOfTheProbeWouldNotPay() {
        // 64x36: the probe's other six patches would be 17% of the image at full depth.
        JobRun hit = JobRun.of(learning(SIDE, SMALL.withResolution(64, 36), store, null));
        RenderResult.Stored s = hit.session().stored();
        assertTrue(s.hit());
        RenderResult.Learning l = hit.session().learning();
        RenderResult.Budget b = l.budget();
        assertEquals(LearnBudget.EARLY_PROBE, b.probed(), "the probe stopped after its first patches");
        double allowance = LearnBudget.SHARE_OF_SAVING * b.possibleSavingPerPixel() * 64 * 36;
        assertTrue(allowance < (LearnBudget.PROBE - LearnBudget.EARLY_PROBE) * b.costPerPatch(),
            "because the rest of the probe is past the allowance: " + b);
        assertNull(s.check(), "no check on two patches");
        assertEquals(RenderResult.Outcome.RULE_BY_PROBE, l.outcome());
    }
}
