package org.lass.sampling;

import org.lass.features.FeatureExtractor;
import org.lass.features.FeatureSchema;
import org.lass.grid.Node;
import org.lass.model.RefineClassifier;

/**
 * The paper's sampler: refine a node when the model's probability of "refine" is at least the
 * cutoff. One instance per thread, with its own feature buffer and classifier copy, so a decision
 * allocates nothing beyond what the classifier itself does.
 */
public final class LearnedPolicy implements RefinePolicy {
    private final FeatureExtractor extractor;
    private final RefineClassifier classifier;
    private final double cutoff;
    private final double[] features;

    public LearnedPolicy(FeatureSchema schema, RefineClassifier classifier, double cutoff) {
        if (classifier.featureCount() != schema.size()) {
            throw new IllegalArgumentException("model expects " + classifier.featureCount() + " features, the "
                + schema.featureSet().id() + " feature set has " + schema.size());
        }
        if (!(cutoff >= 0 && cutoff <= 1)) {
            throw new IllegalArgumentException("cutoff must be in [0, 1], got " + cutoff);
        }
        this.extractor = new FeatureExtractor(schema);
        this.classifier = classifier.copyForThread();
        this.cutoff = cutoff;
        this.features = new double[schema.size()];
    }

    /** A factory giving each render thread its own policy over a copy of the classifier. */
    public static PolicyFactory factory(FeatureSchema schema, RefineClassifier classifier, double cutoff) {
        // Fail on bad arguments now, not on the render threads.
        new LearnedPolicy(schema, classifier, cutoff);
        return settings -> new LearnedPolicy(schema, classifier, cutoff);
    }

    @Override
    public String name() {
        return "learned";
    }

    @Override
    public boolean refine(Node node) {
        extractor.extract(node, features);
        return classifier.probabilityOfRefine(features) >= cutoff;
    }
}
