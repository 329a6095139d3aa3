package org.lass.sampling;

import org.lass.features.LabelKind;

/** The built-in policies by name. */
public final class Policies {
    private Policies() {
    }

    /** Factory for {@code full}, {@code contrast} or {@code oracle}; the learned policy needs a model. */
    public static PolicyFactory factory(String name, LabelKind label, double threshold) {
        switch (name) {
            case "full":
                return s -> new FullPolicy();
            case "contrast":
                return s -> new ContrastPolicy();
            case "oracle":
                if (!(threshold >= 0) || Double.isInfinite(threshold)) {
                    throw new IllegalArgumentException("oracle threshold must be a finite number >= 0, got " + threshold);
                }
                return s -> new OraclePolicy(label, threshold);
            default:
                throw new IllegalArgumentException("unknown policy '" + name + "' (expected full, contrast or oracle;"
                    + " the learned policy is selected with --adaptive MODEL)");
        }
    }
}
