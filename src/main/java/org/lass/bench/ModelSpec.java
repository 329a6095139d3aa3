package org.lass.bench;

import org.lass.features.FeatureSchema;
import org.lass.model.RefineClassifier;
import org.lass.sampling.LearnedPolicy;
import org.lass.sampling.PolicyFactory;
import org.lass.training.Balance;

/** One model of the bench: a classifier spec ({@code j48}, {@code reptree}, ...) and a weighting, on a training set. */
public record ModelSpec(String classifier, Balance balance, Variant variant) {
    public String id() {
        return classifier.split(" ")[0] + "-" + balance.id() + "-" + variant.id();
    }

    /** The learned policy of this model's trained {@code backend} at cutoff (or score threshold) {@code cut}. */
    PolicyFactory policy(RefineClassifier backend, double cut) {
        return LearnedPolicy.factory(FeatureSchema.of(variant.featureSet()), backend, cut, variant.levelScale());
    }
}
