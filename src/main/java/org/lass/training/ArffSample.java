package org.lass.training;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import org.lass.model.ArffInput;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.model.ModelTarget;
import org.lass.model.WekaSchema;
import weka.core.Instance;
import weka.core.Instances;

/**
 * Reads a lass ARFF with bounded memory: its target, and a stratified, seeded sample of its
 * instances reweighted to their true totals ({@link InstanceSample}).
 */
public final class ArffSample {
    /** Score ARFFs: nodes whose score exceeds this share of T are all kept; the rest are sampled. */
    public static final double SCORE_KEEP_FRACTION = 0.1;

    private ArffSample() {
    }

    /**
     * The target of a lass ARFF, from its last attribute.
     *
     * @throws IllegalArgumentException when the file is not an ARFF or its last attribute is no lass target
     */
    public static ModelTarget targetOf(Path arff) throws IOException {
        try (ArffInput input = ArffInput.open(arff)) {
            Instances structure = input.structure();
            ModelTarget target = ModelTarget.of(structure);
            if (target == null) {
                FeatureSet set = WekaSchema.featureSetOf(structure);
                throw new IllegalArgumentException("ARFF " + arff + " is not a lass ARFF: " + WekaSchema.firstMismatch(structure,
                    FeatureSchema.of(set == null ? FeatureSet.PAPER : set)));
            }
            return target;
        }
    }

    /**
     * Streams a lass ARFF ({@code .gz} too) keeping at most {@code maxInstances}: every positive
     * (unless positives alone exceed the limit) and a seeded uniform sample of negatives. Kept
     * instances of a subsampled class carry weight (class total / kept of that class).
     *
     * @param expected the feature set the caller expects, or {@code null} to take the ARFF's
     */
    public static LoadedData load(Path arff, int maxInstances, long seed, FeatureSet expected) throws IOException {
        return load(arff, maxInstances, seed, expected, null, 1.0);
    }

    /** As {@link #load(Path, int, long, FeatureSet, Double, double)} with one threshold for every level. */
    public static LoadedData load(Path arff, int maxInstances, long seed, FeatureSet expected, Double threshold)
        throws IOException {
        return load(arff, maxInstances, seed, expected, threshold, 1.0);
    }

    /**
     * As {@link #load(Path, int, long, FeatureSet)}; for a score ARFF ({@code threshold} = its label
     * threshold T, required) the kept stratum is the nodes with score above
     * {@link #SCORE_KEEP_FRACTION} T, the sampled one the rest, and the counts are of score > T;
     * T is scaled by {@code levelScale^level} (feature 0) as the label rule does.
     */
    public static LoadedData load(Path arff, int maxInstances, long seed, FeatureSet expected, Double threshold,
                                  double levelScale) throws IOException {
        ArffSet.requireFiles(List.of(arff));
        InstanceSample sample = null;
        Instances structure;
        FeatureSet set;
        try (ArffInput input = ArffInput.open(arff)) {
            structure = input.structure();
            set = expected != null ? expected : WekaSchema.featureSetOf(structure);
            if (set == null) {
                throw new IllegalArgumentException("ARFF " + arff + " is not a lass ARFF (relation '"
                    + structure.relationName() + "'): " + WekaSchema.firstMismatch(structure, FeatureSchema.of(FeatureSet.PAPER)));
            }
            String mismatch = WekaSchema.firstMismatch(structure, FeatureSchema.of(set));
            if (mismatch != null) {
                throw new IllegalArgumentException("ARFF " + arff + " does not fit the " + set.id() + " feature set: " + mismatch);
            }
            structure.setClassIndex(structure.numAttributes() - 1);
            boolean score = structure.classAttribute().isNumeric();
            if (score && threshold == null) {
                throw new IllegalArgumentException("score ARFF " + arff + " needs its label threshold T to be loaded");
            }
            sample = new InstanceSample(maxInstances, seed, score, threshold, levelScale);
            Instance row;
            while ((row = input.next(structure)) != null) {
                try {
                    sample.offer(row.toDoubleArray());
                } catch (RuntimeException e) {
                    throw new IllegalArgumentException("bad data in ARFF " + input.where() + ": " + e.getMessage());
                }
            }
        }
        return sample.toData(structure, set, "ARFF " + arff);
    }
}
