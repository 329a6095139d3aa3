package org.lass.render;

import java.io.Serializable;

import org.lass.features.LabelKind;

/**
 * How nodes are labelled (the oracle's rule, a training render's labels, and what a given model
 * must have been trained with): null keeps the default ({@code training.RenderDefaults}'s
 * {@code LABEL}, {@code THRESHOLD} or {@code LEARN_THRESHOLD} when learning in the render, and
 * {@code LEVEL_SCALE}) or, for a model, its own. What a job asks for, not the rule it renders
 * with: {@code features.LabelRule} is that, complete and checked ({@link RenderJob#labelRule});
 * {@code model.ModelLabelSettings} is what a model file says it was trained with.
 *
 * @param label mean colour change or mean squared change of the fill
 * @param threshold label threshold T (summed RGB change), finite and at least 0
 * @param levelScale the threshold's factor per level
 */
public record LabelSettings(LabelKind label, Double threshold, Double levelScale) implements Serializable {
    private static final long serialVersionUID = 1L;

    /** Every value its default. */
    public static final LabelSettings DEFAULT = new LabelSettings(null, null, null);

    /** These labels with threshold {@code t}. */
    public LabelSettings withThreshold(Double t) {
        return new LabelSettings(label, t, levelScale);
    }
}
