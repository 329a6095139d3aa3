package org.lass.learning;

import org.lass.features.LabelRule;
import org.lass.model.ModelFile;
import org.lass.model.ModelInfo;
import org.lass.model.RefineClassifier;
import org.lass.sampling.Policies;
import org.lass.sampling.SamplerSettings;
import org.lass.training.Balance;
import org.lass.training.InstanceSample;
import org.lass.training.RenderDefaults;
import org.lass.training.Trainer;

/**
 * The early check of a learning that trains and matches the rule, after a share of its patches: a
 * model of those, matched on the held-out ones so far at the point estimate (not the bound: few
 * patches make a bound wide), that reaches the rule's error at no cutoff, or only with {@link
 * #EARLY_LOSS} times its samples, cannot win; the learning then hands the buckets to the rule
 * without training again. Otherwise the check says what the match's bound cost ({@link PatchAim}).
 */
final class EarlyCheck {
    /**
     * A model of the first patches loses plainly when it needs this many times the rule's samples
     * at the rule's error on the held-out ones so far: the final match decides anything closer.
     */
    static final double EARLY_LOSS = 1.25;
    /** The early match's confidence: its point estimate (a bound over few patches is wide). */
    static final double EARLY_CONFIDENCE = 0.5;

    /** A model of the first patches that lost plainly: its training, the back end it was matched with, the match. */
    record Early(Trainer.FixedTraining training, RefineClassifier backend, QualityMatch.Match match) {
    }

    /**
     * What the check found.
     *
     * @param early the model that lost plainly, or null
     * @param aim what the match's bound cost a model that did not lose, or null (it lost, was constant,
     *     or the rule made no error on the held-out patches)
     * @param matched whether a match ran (not for a constant model)
     * @param matchNanos the match's wall time
     */
    record Result(Early early, PatchAim aim, boolean matched, long matchNanos) {
        boolean lost() {
            return early != null;
        }
    }

    private EarlyCheck() {
    }

    /**
     * Trains a model of the patches so far and matches it on the held-out ones.
     *
     * @param spread a probability model's cutoff spread
     * @param slack the error the buckets may have over the rule's on the match patches
     */
    static Result run(InstanceSample sample, String classifier, Balance balance, ModelInfo info, LabelRule rule,
                      QualityMatch match, double spread, double slack, SamplerSettings settings) throws Exception {
        Trainer.FixedTraining trained = Trainer.trainFixed(sample, classifier, balance, info);
        if (trained.constant()) {
            return new Result(null, null, false, 0);
        }
        long matchStart = System.nanoTime();
        ModelFile file = trained.model();
        // Weka's own tree, not compiled: the match queries each held-out node once, a few thousand of them.
        RefineClassifier queried = file.backend(false);
        QualityMatch.Match[] both = match.matches(Policies.factory("contrast", rule), new LearnedModel(
            file.schema(), queried, file.labels().levelScale(), spread, info.labels().threshold()), slack,
            new double[] {EARLY_CONFIDENCE, RenderDefaults.MATCH_CONFIDENCE}, settings);
        QualityMatch.Match m = both[0];
        long matchNanos = System.nanoTime() - matchStart;
        boolean lost = m.reference().squaredError() > 0
            && (!m.reached() || m.cost().samples() >= EARLY_LOSS * m.reference().samples());
        if (lost) {
            return new Result(new Early(trained, queried, m), null, true, matchNanos);
        }
        PatchAim aim = null;
        if (m.reference().squaredError() > 0 && m.reached()) {
            aim = new PatchAim(Math.max(0, both[1].cost().samples() - m.cost().samples())
                / (double) Math.max(1, m.reference().samples()), match.buckets());
        }
        return new Result(null, aim, true, matchNanos);
    }
}
