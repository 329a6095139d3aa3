package org.lass.model;

import java.util.Objects;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;

/**
 * What a model's labels and decisions were made with, and so what a render that queries it must
 * match ({@link ModelFit}): the feature set, the label kind and target, Sunflow's {@code aa}
 * depths, the label threshold and its level scale, and the cutoff (and spread) the model was made
 * for. A {@code null} value means unknown (an imported model, a partial description); the level
 * scale and the cutoff spread read their defaults instead. Part of {@link ModelInfo}; built with
 * {@link ModelInfo#builder()}.
 */
public final class ModelLabelSettings {
    private final FeatureSet featureSet;
    private final LabelKind labelKind;
    private final ModelTarget target;
    private final Integer aaMinDepth;
    private final Integer aaMaxDepth;
    private final Double threshold;
    private final Double levelScale;
    private final Double cutoff;
    private final Double cutoffSpread;

    ModelLabelSettings(FeatureSet featureSet, LabelKind labelKind, ModelTarget target, Integer aaMinDepth, Integer aaMaxDepth,
                  Double threshold, Double levelScale, Double cutoff, Double cutoffSpread) {
        this.featureSet = featureSet;
        this.labelKind = labelKind;
        this.target = target;
        this.aaMinDepth = aaMinDepth;
        this.aaMaxDepth = aaMaxDepth;
        this.threshold = threshold;
        this.levelScale = levelScale;
        this.cutoff = cutoff;
        this.cutoffSpread = cutoffSpread;
    }

    /**
     * The checks of values read from a file (info.json, an ARFF's comment): a level scale that is a
     * positive number, a cutoff in [0, 1], a cutoff spread in [0, 1).
     *
     * @throws IllegalArgumentException naming the field
     */
    static void checkRead(Double levelScale, Double cutoff, Double cutoffSpread) {
        if (levelScale != null && !(levelScale > 0 && Double.isFinite(levelScale))) {
            throw new IllegalArgumentException("metadata field levelScale is not a positive number");
        }
        if (cutoff != null && !(cutoff >= 0 && cutoff <= 1)) {
            throw new IllegalArgumentException("metadata field cutoff is not a number in [0, 1]");
        }
        if (cutoffSpread != null && !(cutoffSpread >= 0 && cutoffSpread < 1)) {
            throw new IllegalArgumentException("metadata field cutoffSpread is not a number in [0, 1)");
        }
    }

    public FeatureSet featureSet() {
        return featureSet;
    }

    public LabelKind labelKind() {
        return labelKind;
    }

    /**
     * What the model predicts: the class (P(refine)) or the label score. Model files written before
     * the field existed hold class models; {@link ModelFile#load} fills it from the header.
     */
    public ModelTarget target() {
        return target;
    }

    /** Sunflow's {@code aa} minimum depth of the training render. */
    public Integer aaMinDepth() {
        return aaMinDepth;
    }

    /** Sunflow's {@code aa} maximum depth D of the training render. */
    public Integer aaMaxDepth() {
        return aaMaxDepth;
    }

    /** Label threshold T. */
    public Double threshold() {
        return threshold;
    }

    /**
     * The label threshold's factor per level ({@link LabelRule}): 1 (the paper's one threshold) for
     * models written before the field existed and for imported models.
     */
    public double levelScale() {
        return levelScale == null ? LabelRule.PAPER_LEVEL_SCALE : levelScale;
    }

    /** The level scale as recorded: {@code null} when the model does not say (see {@link #levelScale()}). */
    Double recordedLevelScale() {
        return levelScale;
    }

    /**
     * The cutoff the model was made for (P(refine), or for a score model the level-0 score
     * threshold): a render that learned its model records the one it rendered with, and
     * {@code --adaptive} uses it when no {@code --cutoff} is given. Null for models trained by
     * {@code train} (0.5 applies, or a score model's label threshold).
     */
    public Double cutoff() {
        return cutoff;
    }

    /**
     * The cutoff spread the model was made for ({@link org.lass.sampling.LearnedPolicy}): 0 for
     * models without one (written before the field existed, trained by {@code train}, imported).
     */
    public double cutoffSpread() {
        return cutoffSpread == null ? 0 : cutoffSpread;
    }

    /** The cutoff spread as recorded: {@code null} when the model has none (see {@link #cutoffSpread()}). */
    Double recordedCutoffSpread() {
        return cutoffSpread;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof ModelLabelSettings s && featureSet == s.featureSet && labelKind == s.labelKind && target == s.target
            && Objects.equals(aaMinDepth, s.aaMinDepth) && Objects.equals(aaMaxDepth, s.aaMaxDepth)
            && Objects.equals(threshold, s.threshold) && Objects.equals(levelScale, s.levelScale)
            && Objects.equals(cutoff, s.cutoff) && Objects.equals(cutoffSpread, s.cutoffSpread);
    }

    @Override
    public int hashCode() {
        return Objects.hash(featureSet, labelKind, target, aaMinDepth, aaMaxDepth, threshold, levelScale, cutoff, cutoffSpread);
    }

    @Override
    public String toString() {
        return "ModelLabelSettings(featureSet=" + featureSet + ", labelKind=" + labelKind + ", target=" + target + ", aa="
            + aaMinDepth + ".." + aaMaxDepth + ", threshold=" + threshold + ", levelScale=" + levelScale + ", cutoff="
            + cutoff + ", cutoffSpread=" + cutoffSpread + ")";
    }
}
