package org.lass.training;

import java.util.Locale;

/**
 * How the trainer weighs instances against the rarity of the refine class. For score targets
 * "the classes" are score above and at most the label threshold T.
 */
public enum Balance {
    /** Train on the true class proportions. */
    NONE,
    /** Reweight instances so both classes carry equal total weight (J48 and NaiveBayes honour weights). */
    WEIGHT,
    /** Wrap the classifier in Weka's CostSensitiveClassifier, a missed refine costing (negatives / positives). */
    COST,
    /**
     * Weight each instance by the squared error it leaves when skipped ({@link ErrorWeights}):
     * trains for what PSNR measures. Needs the label score, so score ARFFs only.
     */
    ERROR;

    public String id() {
        return name().toLowerCase(Locale.ROOT);
    }

    public static Balance parse(String text) {
        for (Balance b : values()) {
            if (b.id().equalsIgnoreCase(text.trim())) {
                return b;
            }
        }
        throw new IllegalArgumentException("unknown balance '" + text + "' (expected none, weight, cost or error)");
    }
}
