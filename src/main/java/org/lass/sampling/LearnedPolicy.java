package org.lass.sampling;

import org.lass.features.FeatureExtractor;
import org.lass.features.FeatureSchema;
import org.lass.features.LabelRule;
import org.lass.grid.Node;
import org.lass.model.RefineClassifier;

/**
 * The paper's sampler: refine a node when the model's probability of "refine" is at least the
 * cutoff; for a model that predicts the label score, when the predicted score is at least the
 * threshold of the node's level ({@code cutoff * levelScale^level}, as a {@link LabelRule} would
 * label it). One instance per thread, with its own feature buffer and classifier copy, so a
 * decision allocates nothing beyond what the classifier itself does.
 */
public final class LearnedPolicy implements RefinePolicy {
    private final FeatureExtractor extractor;
    private final RefineClassifier classifier;
    private final double cutoff;
    private final double[] features;
    /** Score models: the threshold per level, indexed by level + LEVEL_OFFSET. */
    private final double[] levelThresholds;
    private static final int LEVEL_OFFSET = 8;

    /** A policy over a probability model (or a score model with the paper's one threshold for all levels). */
    public LearnedPolicy(FeatureSchema schema, RefineClassifier classifier, double cutoff) {
        this(schema, classifier, cutoff, LabelRule.PAPER_LEVEL_SCALE);
    }

    /**
     * @param cutoff for a probability model the cutoff in [0, 1]; for a score model the level-0
     *     score threshold (finite, at least 0)
     * @param levelScale for a score model, the threshold's factor per level (ignored otherwise)
     */
    public LearnedPolicy(FeatureSchema schema, RefineClassifier classifier, double cutoff, double levelScale) {
        if (classifier.featureCount() != schema.size()) {
            throw new IllegalArgumentException("model expects " + classifier.featureCount() + " features, the "
                + schema.featureSet().id() + " feature set has " + schema.size());
        }
        if (classifier.predictsScore()) {
            // Validates threshold and scale with the label's own rules.
            LabelRule rule = new LabelRule(org.lass.features.LabelKind.MEAN, cutoff, levelScale);
            levelThresholds = new double[2 * LEVEL_OFFSET + 1];
            for (int i = 0; i < levelThresholds.length; i++) {
                levelThresholds[i] = rule.thresholdAt(i - LEVEL_OFFSET);
            }
        } else {
            if (!(cutoff >= 0 && cutoff <= 1)) {
                throw new IllegalArgumentException("cutoff must be in [0, 1], got " + cutoff);
            }
            levelThresholds = null;
        }
        this.extractor = new FeatureExtractor(schema);
        this.classifier = classifier.copyForThread();
        this.cutoff = cutoff;
        this.features = new double[schema.size()];
    }

    /** A factory giving each render thread its own policy over a copy of the classifier. */
    public static PolicyFactory factory(FeatureSchema schema, RefineClassifier classifier, double cutoff) {
        return factory(schema, classifier, cutoff, LabelRule.PAPER_LEVEL_SCALE);
    }

    /** As {@link #factory(FeatureSchema, RefineClassifier, double)} with a score model's level scale. */
    public static PolicyFactory factory(FeatureSchema schema, RefineClassifier classifier, double cutoff,
                                        double levelScale) {
        // Fail on bad arguments now, not on the render threads.
        new LearnedPolicy(schema, classifier, cutoff, levelScale);
        return settings -> new LearnedPolicy(schema, classifier, cutoff, levelScale);
    }

    @Override
    public String name() {
        return "learned";
    }

    @Override
    public boolean wantsContext() {
        return extractor.schema().featureSet().needsContext();
    }

    @Override
    public boolean refine(Node node) {
        extractor.extract(node, features);
        double out = classifier.probabilityOfRefine(features);
        if (levelThresholds == null) {
            return out >= cutoff;
        }
        int at = Math.max(0, Math.min(levelThresholds.length - 1, node.level + LEVEL_OFFSET));
        return out >= levelThresholds[at];
    }
}
