package org.lass.training;

import java.util.Locale;

/** How the trainer counters the rarity of the refine class. */
public enum Balance {
    /** Train on the true class proportions. */
    NONE,
    /** Reweight instances so both classes carry equal total weight (J48 and NaiveBayes honour weights). */
    WEIGHT,
    /** Wrap the classifier in Weka's CostSensitiveClassifier, a missed refine costing (negatives / positives). */
    COST;

    public String id() {
        return name().toLowerCase(Locale.ROOT);
    }

    public static Balance parse(String text) {
        for (Balance b : values()) {
            if (b.id().equalsIgnoreCase(text.trim())) {
                return b;
            }
        }
        throw new IllegalArgumentException("unknown balance '" + text + "' (expected none, weight or cost)");
    }
}
