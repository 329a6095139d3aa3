package org.lass.features;

import java.util.Locale;

/** How a node's "refine" label is computed from its full-depth samples. */
public enum LabelKind {
    /** Summed absolute RGB difference of the node's mean colour, corners against full depth (paper). */
    MEAN,
    /** Mean squared difference between the bilinear fill and the full-depth samples, per channel. */
    MSE;

    public String id() {
        return name().toLowerCase(Locale.ROOT);
    }

    public static LabelKind parse(String text) {
        for (LabelKind k : values()) {
            if (k.id().equalsIgnoreCase(text.trim())) {
                return k;
            }
        }
        throw new IllegalArgumentException("unknown label '" + text + "' (expected mean or mse)");
    }
}
