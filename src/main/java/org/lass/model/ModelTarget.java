package org.lass.model;

import java.util.Locale;
import org.lass.features.FeatureSchema;
import weka.core.Attribute;
import weka.core.Instances;

/**
 * What a lass ARFF and a model trained on it predict: the nominal class {@code refine {no,yes}}
 * (score above the label threshold T) or the node's numeric label score itself
 * ({@value WekaSchema#SCORE_NAME}), from which "refine" is "score above a threshold".
 */
public enum ModelTarget {
    /** The nominal class {@code refine {no,yes}}; a model gives P(refine). */
    CLASS,
    /** The numeric label score ({@code label_score}); a model gives a predicted score. */
    SCORE;

    public String id() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** Name of the target attribute in ARFF headers. */
    public String attributeName() {
        return this == CLASS ? FeatureSchema.CLASS_NAME : WekaSchema.SCORE_NAME;
    }

    public static ModelTarget parse(String text) {
        for (ModelTarget t : values()) {
            if (t.id().equalsIgnoreCase(text.trim())) {
                return t;
            }
        }
        throw new IllegalArgumentException("unknown target '" + text + "' (expected class or score)");
    }

    /** The target of a header whose last attribute is a lass target, or {@code null} when it is neither. */
    public static ModelTarget of(Instances header) {
        if (header.numAttributes() == 0) {
            return null;
        }
        Attribute last = header.attribute(header.numAttributes() - 1);
        if (last.name().equals(WekaSchema.SCORE_NAME) && last.isNumeric()) {
            return SCORE;
        }
        if (last.name().equals(FeatureSchema.CLASS_NAME) && last.isNominal()) {
            return CLASS;
        }
        return null;
    }
}
