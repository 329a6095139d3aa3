package org.lass.training;

import org.lass.features.FeatureSet;

/**
 * The defaults of a render that learns inside itself ({@code render --learn} and {@code preview
 * --learn}), in one place so the window cannot drift from the command line (docs/design.md).
 */
public final class LearnDefaults {
    /** Label threshold T. */
    public static final double THRESHOLD = 0.05;
    /** The cutoff before the quality match sets it (and for a constant model, which has no use for one). */
    public static final double CUTOFF = 0.4;
    /**
     * The cutoff spread of a learned probability model (sampling.LearnedPolicy): each leaf's nodes
     * spread over +-0.05 around its probability, so the quality match can take part of a leaf.
     */
    public static final double CUTOFF_SPREAD = 0.1;
    /** The quality match's confidence that the whole image's error stays within the rule's. */
    public static final double MATCH_CONFIDENCE = 0.75;
    /** Instances kept in memory. */
    public static final int MAX_INSTANCES = 20_000;
    /** REPTree trained twice as fast as J48 and gave the better render. */
    public static final String CLASSIFIER = "reptree";
    public static final Balance BALANCE = Balance.WEIGHT;
    public static final FeatureSet FEATURES = FeatureSet.CONTEXT;
    public static final long SEED = 1;

    private LearnDefaults() {
    }
}
