package org.lass.render;

import java.io.Serializable;

import org.lass.features.LabelKind;

/**
 * How nodes are labelled (the oracle's rule, a training render's labels, and what a given model
 * must have been trained with): null keeps the default ({@code training.RenderDefaults}: mean,
 * T 0.1 or 0.05 when learning in the render, level scale 2) or, for a model, its own.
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
