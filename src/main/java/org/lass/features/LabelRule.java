package org.lass.features;

import org.lass.grid.Node;

/**
 * When a node counts as needing refinement: its label score ({@link NodeLabel#score}) exceeds the
 * threshold of its level, {@code threshold * levelScale^level}. A level scale of 1 is the paper's
 * label (one threshold for every level); 2 doubles the threshold per level as Sunflow's contrast
 * test does, which asks less of the small nodes whose error covers a quarter of their parent's
 * area. The oracle, the training labels and a score model's decisions all read their thresholds
 * from here.
 *
 * @param kind how the score is computed
 * @param threshold the threshold at level 0 (a one-pixel node), finite and at least 0
 * @param levelScale the factor per level, finite and positive
 */
public record LabelRule(LabelKind kind, double threshold, double levelScale) {
    /** The paper's rule: one threshold at every level. */
    public static final double PAPER_LEVEL_SCALE = 1.0;
    /** The default for new models and the oracle: Sunflow's doubling per level (measured best, docs/lab-notebook.md). */
    public static final double DEFAULT_LEVEL_SCALE = 2.0;
    /** The default label, by name: the paper's change of the node's mean colour. */
    public static final String DEFAULT_KIND_NAME = "mean";
    /** The default level-0 threshold T of the oracle and of training labels (Sunflow's own contrast threshold). */
    public static final double DEFAULT_THRESHOLD = 0.1;

    public LabelRule {
        if (kind == null) {
            throw new IllegalArgumentException("label kind must be given");
        }
        if (!(threshold >= 0) || Double.isInfinite(threshold)) {
            throw new IllegalArgumentException("label threshold must be a finite number >= 0, got " + threshold);
        }
        if (!(levelScale > 0) || Double.isInfinite(levelScale)) {
            throw new IllegalArgumentException("label level scale must be a finite number > 0, got " + levelScale);
        }
    }

    /** The threshold at a level (level 0 is one pixel; negative for nodes larger than a pixel). */
    public double thresholdAt(int level) {
        return threshold * levelFactor(levelScale, level);
    }

    /** {@code levelScale^level}: the factor of the level-0 threshold at a level (exactly 1 for the paper's rule). */
    public static double levelFactor(double levelScale, double level) {
        return levelScale == 1.0 ? 1.0 : Math.pow(levelScale, level);
    }

    /** Whether a score at a level is above its threshold. */
    public boolean refine(double score, int level) {
        return score > thresholdAt(level);
    }

    /** Whether a node of a full-depth grid needs refinement. */
    public boolean refine(Node node) {
        return refine(NodeLabel.score(kind, node), node.level);
    }
}
