package org.lass.render;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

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

/**
 * {@code --adaptive MODEL --match} with a model saved with its cutoff (issue 32: a model is paid
 * for): at the default share the render traces the probe's full-depth patches only, checks the
 * saved cutoff on them ({@code learning.StoredCutoff}, as a store hit) and, when they confirm it,
 * renders at it with no match, within {@code --learn}'s promise on another camera of the set; a
 * saved cutoff the probe shows plainly off is not rendered with; a share the user gives is traced
 * whole and matched as before. Read from the typed results, at 160x90.
 */
class MatchSavedCutoffTest {
    /** The store hit's scenes and size: a match of a saved model is checked as a hit is. */
    static final Path TEAPOT = StoreHitTest.TEAPOT;
    static final Path SIDE = StoreHitTest.SIDE;
    static final ImageSettings SMALL = StoreHitTest.SMALL;

    @TempDir
    static Path folder;
    static Path saved;

    /** gumbo_teapot learns (its share traced whole, the model matched and rendered with) and saves its model. */
    @BeforeAll
    static void learnAndSave() throws Exception {
        saved = folder.resolve("teapot.model");
        JobRun learned = JobRun.of(RenderJob.of(TEAPOT).withImage(SMALL).withPolicy(new PolicyChoice.Learn(null, 0.3, null))
            .withOutputs(new Outputs(null, null, null, saved, null)));
        assertEquals(RenderResult.Outcome.LEARNED, learned.session().learning().outcome(), learned.result().toString());
        assertNotNull(ModelFile.load(saved).labels().cutoff(), "the saved model carries its matched cutoff");
    }

    private static RenderJob match(Path model, Double share) {
        return RenderJob.of(SIDE).withImage(SMALL).withPolicy(new PolicyChoice.Match(model, share, null));
    }

    @Test
    void theProbeConfirmsTheSavedCutoffAndNoOtherPatchIsTraced() throws Exception {
        Path reference = folder.resolve("side-full.png");
        JobRun.of(RenderJob.of(SIDE).withImage(SMALL).withPolicy(Jobs.policy(Policies.FULL))
            .withOutputs(Jobs.writing(reference)));
        JobRun r = JobRun.of(match(saved, null).withOutputs(Outputs.NONE.withReference(reference)));
        RenderResult.Learning l = r.session().learning();
        RenderResult.CutoffCheck check = l.check();
        assertNotNull(check, "a match at the default share checks the saved cutoff: " + l);
        assertTrue(check.kept(), "the cutoff matched on the teapot view holds on the side view's probe: " + check);
        assertEquals(LearnBudget.PROBE, check.patches());
        assertEquals(ModelFile.load(saved).labels().cutoff(), check.cutoff());
        assertEquals(check.cutoff(), r.session().cutoff(), "the buckets render at the saved cutoff");
        assertEquals(RenderResult.Outcome.LEARNED, l.outcome());
        assertEquals(LearnBudget.PROBE, l.patches().count(), "the probe's patches only");
        assertNull(l.training(), "nothing trained");
        assertNull(l.match(), "no match: the probe confirmed the cutoff");
        assertNull(r.session().stored(), "no store involved");
        // --learn's promise on the whole image: never more than 0.5 dB under the rule at its contrast.
        JobRun rule = JobRun.of(RenderJob.of(SIDE).withImage(SMALL).withPolicy(Jobs.policy(Policies.CONTRAST))
            .withOutputs(Outputs.NONE.withReference(reference)));
        assertTrue(r.error().psnr() >= rule.error().psnr() - StoredCutoff.PROMISE_DB,
            r.error().psnr() + " dB against the rule's " + rule.error().psnr());
    }

    @Test
    void aSavedCutoffTheProbeShowsPlainlyOffIsNotRenderedWith() throws Exception {
        Path off = folder.resolve("off.model");
        ModelFile m = ModelFile.load(saved);
        // P(refine) >= 1 almost never holds: this cutoff leaves nearly every node unrefined.
        ModelFile.of(m.classifier(), m.header(), m.info().toBuilder().cutoff(1.0).build()).save(off);
        JobRun r = JobRun.of(match(off, null));
        RenderResult.Learning l = r.session().learning();
        assertNotNull(l.check(), l.toString());
        assertFalse(l.check().kept(), l.check().toString());
        assertTrue(l.check().lowerRatio() > 1, "its error plainly above the rule's on the probe: " + l.check());
        assertTrue(l.match() != null || l.outcome() == RenderResult.Outcome.RULE_BY_PROBE, l.toString());
        assertTrue(r.session().cutoff() != 1.0 || l.outcome() != RenderResult.Outcome.LEARNED,
            "the buckets do not render at the cutoff the probe refused");
    }

    @Test
    void aShareTheUserGivesIsTracedWholeAndMatched() {
        JobRun r = JobRun.of(match(saved, 0.3));
        RenderResult.Learning l = r.session().learning();
        assertNull(l.check(), "no check: the share is traced whole");
        assertTrue(l.patches().count() > LearnBudget.PROBE, l.toString());
        assertNotNull(l.match(), l.toString());
    }
}
