package org.lass.model;

import java.util.Random;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import weka.core.DenseInstance;
import weka.core.Instances;

/** Synthetic lass instances with a known rule, for tests. */
public final class SyntheticData {
    private SyntheticData() {
    }

    /** Random features: level in {0, 1}, colours uniform in [0, 1] as floats (like display colours), extended ones plausible. */
    public static double[] features(FeatureSchema schema, Random random) {
        double[] f = new double[schema.size()];
        f[0] = random.nextInt(2);
        for (int i = 1; i < 13; i++) {
            f[i] = (float) random.nextDouble();
        }
        if (schema.featureSet() == FeatureSet.EXTENDED) {
            f[13] = random.nextInt(2);
            f[14] = random.nextInt(2);
            f[15] = (float) (random.nextDouble() * 2 - 1);
            f[16] = (float) random.nextDouble();
            f[17] = Math.abs(f[1] - f[4]) + Math.abs(f[2] - f[5]);
            f[18] = random.nextInt(5);
        }
        return f;
    }

    /** The rule: corners differ strongly in red or green, more readily at level 0; plus label noise. */
    public static boolean refine(double[] f, double noise, Random random) {
        double contrast = Math.abs(f[1] - f[10]) + Math.abs(f[5] - f[8]);
        boolean rule = contrast > (f[0] == 0 ? 1.1 : 1.3);
        return random.nextDouble() < noise ? !rule : rule;
    }

    /** {@code n} instances, unit weights. */
    public static Instances instances(FeatureSet set, int n, double noise, long seed) {
        FeatureSchema schema = FeatureSchema.of(set);
        Instances data = WekaSchema.header(schema);
        Random random = new Random(seed);
        for (int i = 0; i < n; i++) {
            double[] f = features(schema, random);
            double[] v = new double[schema.size() + 1];
            System.arraycopy(f, 0, v, 0, f.length);
            v[schema.size()] = refine(f, noise, random) ? 1 : 0;
            data.add(new DenseInstance(1.0, v));
        }
        return data;
    }

    /**
     * The known score: how far the corner contrast exceeds a level-dependent bar, halved at level
     * 1, plus small noise; zero for most nodes (like real label scores).
     */
    public static double score(double[] f, double noise, Random random) {
        double contrast = Math.abs(f[1] - f[10]) + Math.abs(f[5] - f[8]);
        double s = Math.max(0, contrast - (f[0] == 0 ? 0.9 : 1.1)) * (f[0] == 0 ? 1.0 : 0.5);
        return Math.max(0, s + noise * (random.nextDouble() - 0.5));
    }

    /** {@code n} score instances (target {@code label_score}), unit weights. */
    public static Instances scoreInstances(FeatureSet set, int n, double noise, long seed) {
        FeatureSchema schema = FeatureSchema.of(set);
        Instances data = WekaSchema.header(schema, ModelTarget.SCORE);
        Random random = new Random(seed);
        for (int i = 0; i < n; i++) {
            double[] f = features(schema, random);
            double[] v = new double[schema.size() + 1];
            System.arraycopy(f, 0, v, 0, f.length);
            v[schema.size()] = score(f, noise, random);
            data.add(new DenseInstance(1.0, v));
        }
        return data;
    }
}
