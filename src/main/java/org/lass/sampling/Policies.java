package org.lass.sampling;

import org.lass.features.LabelRule;

/** The built-in policies by name. */
public final class Policies {
    private Policies() {
    }

    /** Factory for {@code full}, {@code contrast} or {@code oracle}; the learned policy needs a model. */
    public static PolicyFactory factory(String name, LabelRule rule) {
        switch (name) {
            case "full":
                return s -> new FullPolicy();
            case "contrast":
                return s -> new ContrastPolicy();
            case "oracle":
                return s -> new OraclePolicy(rule);
            default:
                throw new IllegalArgumentException("unknown policy '" + name + "' (expected full, contrast or oracle;"
                    + " the learned policy is selected with --adaptive MODEL)");
        }
    }
}
