package org.lass.training;

import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.lass.model.ModelTarget;

/**
 * The one source of lass's render defaults: the label threshold and cutoff of a plain render, the
 * trainer of {@code render --train} (and {@code lass train}), and those of a render that learns
 * inside itself ({@code render --learn} and {@code preview --learn}), so the window, the trainer and
 * the command line cannot drift apart (docs/design.md). It sits in {@code training} because the
 * trainer's own settings ({@link TrainerOptions}) read it; {@code render.RenderJob} fills its
 * unset values from here, and the flags' help texts print these constants. A value a flag's
 * annotation must name has its name here too ({@code _NAME}: an annotation takes only constants),
 * parsed once into the typed value beside it.
 *
 * <p>Not here: Sunflow's own defaults ({@code sampling.SunflowDefaults}), the learn share
 * ({@code learning.LearnPatches.DEFAULT_SHARE}, a package above this one), the log's verbosity
 * ({@code render.ImageSettings.DEFAULT_VERBOSITY}) and the settings of {@code lass demo} and
 * {@code lass bench}, which are theirs.
 */
public final class RenderDefaults {
    /** Label threshold T of the oracle and of {@code --train}'s labels (Sunflow's own contrast threshold). */
    public static final double THRESHOLD = LabelRule.DEFAULT_THRESHOLD;
    /** Cutoff on P(refine) of a model that has none of its own, and of a training report's headline figures. */
    public static final double CUTOFF = 0.5;
    /** {@code --train}'s classifier. */
    public static final String TRAIN_CLASSIFIER = "j48";
    /** Instances {@code --train} (and {@code lass train}) loads into Weka at most. */
    public static final int TRAIN_MAX_INSTANCES = 400_000;

    /** {@code --learn}'s label threshold T. */
    public static final double LEARN_THRESHOLD = 0.05;
    /** The cutoff before the quality match sets it (and for a constant model, which has no use for one). */
    public static final double LEARN_CUTOFF = 0.4;
    /**
     * The cutoff spread of a learned probability model (sampling.LearnedPolicy): each leaf's nodes
     * spread over +-0.05 around its probability, so the quality match can take part of a leaf.
     */
    public static final double CUTOFF_SPREAD = 0.1;
    /** The quality match's confidence that the whole image's error stays within the rule's. */
    public static final double MATCH_CONFIDENCE = 0.75;
    /** Instances kept in memory. */
    public static final int LEARN_MAX_INSTANCES = 20_000;
    /** REPTree trained twice as fast as J48 and gave the better render. */
    public static final String LEARN_CLASSIFIER = "reptree";
    /** The class balance of every training, by name (a flag's default must be a constant). */
    public static final String BALANCE_NAME = "weight";
    public static final Balance BALANCE = Balance.parse(BALANCE_NAME);
    /** The feature set of a training or learning render, by name. */
    public static final String FEATURES_NAME = "context";
    public static final FeatureSet FEATURES = FeatureSet.parse(FEATURES_NAME);
    /** The label of the oracle and of every training, by name: the paper's change of the node's mean colour. */
    public static final String LABEL_NAME = LabelRule.DEFAULT_KIND_NAME;
    public static final LabelKind LABEL = LabelKind.parse(LABEL_NAME);
    /** The label threshold's factor per level (Sunflow's doubling per level). */
    public static final double LEVEL_SCALE = LabelRule.DEFAULT_LEVEL_SCALE;
    /** What a trained model predicts, by name: the class (refine or not). */
    public static final String TARGET_NAME = "class";
    public static final ModelTarget TARGET = ModelTarget.parse(TARGET_NAME);
    /** Seed of subsampling and cross-validation. */
    public static final long SEED = 1;
    /** Cross-validation folds of {@code --train}'s report. */
    public static final int FOLDS = 10;

    private RenderDefaults() {
    }
}
