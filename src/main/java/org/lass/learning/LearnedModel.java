package org.lass.learning;

import org.lass.features.FeatureSchema;
import org.lass.model.RefineClassifier;

/**
 * A learned model as a {@link QualityMatch} searches and replays it ({@link ModelReplay}): the
 * model, how its output becomes a decision, and its cutoff search range.
 *
 * @param levelScale a score model's threshold factor per level
 * @param spread a probability model's cutoff spread ({@link LearnedPolicy})
 * @param threshold a score model's label threshold T: its cutoffs are searched in [T/8, 8T]
 */
public record LearnedModel(FeatureSchema schema, RefineClassifier classifier, double levelScale, double spread,
                           double threshold) {
    /** Cutoff u of the search, in [0, 1], as the policy's cutoff (P(refine) or a score threshold). */
    public double cutoffAt(double u) {
        return classifier.predictsScore() ? threshold * Math.pow(2, 6 * u - 3) : u;
    }
}
