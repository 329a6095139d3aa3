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
 *
 * <p>A probability model may have a <em>cutoff spread</em> s: each node's probability is moved by
 * {@code s * (h - 1/2)} before the cutoff, h in [0, 1) a hash of the node's subpixel position and
 * size. A tree gives every node of a leaf the same probability, so without it a cutoff takes a
 * leaf's nodes all or none and the error jumps between cutoffs; with it a cutoff near a leaf's
 * value takes a share of that leaf's nodes, and the quality match can set the error it wants.
 * The hash depends on nothing else, so renders stay deterministic.
 */
public final class LearnedPolicy implements RefinePolicy {
    private final FeatureExtractor extractor;
    private final RefineClassifier classifier;
    private final double cutoff;
    private final double spread;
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
        this(schema, classifier, cutoff, levelScale, 0);
    }

    /**
     * @param spread a probability model's cutoff spread, in [0, 1) (0: the plain cutoff); score
     *     models take none
     */
    public LearnedPolicy(FeatureSchema schema, RefineClassifier classifier, double cutoff, double levelScale,
                         double spread) {
        if (!(spread >= 0 && spread < 1)) {
            throw new IllegalArgumentException("cutoff spread must be in [0, 1), got " + spread);
        }
        if (spread > 0 && classifier.predictsScore()) {
            throw new IllegalArgumentException("a score model takes no cutoff spread");
        }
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
        this.spread = spread;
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
        return factory(schema, classifier, cutoff, levelScale, 0);
    }

    /** As above, with a probability model's cutoff spread. */
    public static PolicyFactory factory(FeatureSchema schema, RefineClassifier classifier, double cutoff,
                                        double levelScale, double spread) {
        // Fail on bad arguments now, not on the render threads.
        new LearnedPolicy(schema, classifier, cutoff, levelScale, spread);
        return settings -> new LearnedPolicy(schema, classifier, cutoff, levelScale, spread);
    }

    /**
     * The spread's offset of a node, in [-1/2, 1/2): a hash of its corner's subpixel position and
     * its step (a SplitMix64 finaliser), the same in every bucket and thread that holds the node.
     */
    public static double spreadOffset(Node node) {
        long h = (node.grid.originX + node.x) * 0x9E3779B97F4A7C15L;
        h ^= (node.grid.originY + node.y) * 0xC2B2AE3D27D4EB4FL;
        h ^= node.step * 0x165667B19E3779F9L;
        h ^= h >>> 30;
        h *= 0xBF58476D1CE4E5B9L;
        h ^= h >>> 27;
        h *= 0x94D049BB133111EBL;
        h ^= h >>> 31;
        return (h >>> 11) * 0x1.0p-53 - 0.5;
    }

    /** Whether a probability model's output refines at this cutoff and spread. */
    public static boolean refines(double probability, Node node, double cutoff, double spread) {
        return (spread == 0 ? probability : probability + spread * spreadOffset(node)) >= cutoff;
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
            return refines(out, node, cutoff, spread);
        }
        int at = Math.max(0, Math.min(levelThresholds.length - 1, node.level + LEVEL_OFFSET));
        return out >= levelThresholds[at];
    }
}
