package org.lass.model;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import weka.classifiers.trees.J48;
import weka.core.Instances;
import weka.core.Utils;

class CompiledJ48BackendTest {
    private static J48 train(Instances data, String options) throws Exception {
        J48 j48 = new J48();
        j48.setOptions(Utils.splitOptions(options));
        j48.buildClassifier(data);
        return j48;
    }

    /** Random inputs, half of them with values copied from training rows (split points are training values). */
    private static double[][] probes(Instances data, FeatureSchema schema, int n, long seed) {
        Random random = new Random(seed);
        double[][] out = new double[n][];
        for (int i = 0; i < n; i++) {
            double[] f = SyntheticData.features(schema, random);
            if (i % 2 == 0) {
                double[] row = data.instance(random.nextInt(data.numInstances())).toDoubleArray();
                for (int k = 0; k < f.length; k++) {
                    if (random.nextBoolean()) {
                        f[k] = row[k];
                    }
                }
            }
            out[i] = f;
        }
        return out;
    }

    @ParameterizedTest
    @ValueSource(strings = {"", "-C 0.05 -M 10", "-U -M 1", "-B", "-A", "-doNotMakeSplitPointActualValue", "-O -J", "-S", "-U -A -M 1 -B"})
    void compiledAgreesWithWekaOnProbability(String options) throws Exception {
        FeatureSet set = options.contains("-B") ? FeatureSet.EXTENDED : FeatureSet.PAPER;
        Instances data = SyntheticData.instances(set, 3000, 0.05, 11);
        J48 j48 = train(data, options);
        Instances header = new Instances(data, 0);
        WekaBackend weka = new WekaBackend(j48, header);
        CompiledJ48Backend compiled = CompiledJ48Backend.compile(j48, header);
        assertTrue(compiled.treeNodes() >= (int) j48.measureTreeSize(), compiled.source());
        int differentSides = 0;
        for (double[] f : probes(data, FeatureSchema.of(set), 5000, 5)) {
            double expected = weka.probabilityOfRefine(f);
            double actual = compiled.probabilityOfRefine(f);
            assertEquals(Double.doubleToLongBits(expected), Double.doubleToLongBits(actual),
                () -> "J48 " + options + ": weka " + expected + " compiled " + actual);
            differentSides += expected >= 0.5 ? 1 : 0;
        }
        assertTrue(differentSides > 0, "the probes should reach refine leaves too");
    }

    @Test
    void largeTreesAreSplitIntoSeveralMethodsAndStillAgree() throws Exception {
        // A wiggly boundary plus label noise, unpruned: many splits.
        Instances data = SyntheticData.instances(FeatureSet.PAPER, 20000, 0.0, 3);
        Random random = new Random(8);
        for (int i = 0; i < data.numInstances(); i++) {
            double[] v = data.instance(i).toDoubleArray();
            boolean above = v[1] > 0.5 + 0.45 * Math.sin(60 * v[2]);
            data.instance(i).setClassValue(above ^ random.nextDouble() < 0.1 ? 1 : 0);
        }
        J48 j48 = train(data, "-U -M 1");
        assertTrue(j48.measureTreeSize() > 1000, "want a big tree, got " + j48.measureTreeSize());
        Instances header = new Instances(data, 0);
        CompiledJ48Backend whole = CompiledJ48Backend.compile(j48, header);
        CompiledJ48Backend split = CompiledJ48Backend.compile(j48, header, 50);
        assertTrue(split.source().contains("n20(f)"), "expected many methods");
        WekaBackend weka = new WekaBackend(j48, header);
        for (double[] f : probes(data, FeatureSchema.of(FeatureSet.PAPER), 5000, 9)) {
            double expected = weka.probabilityOfRefine(f);
            assertEquals(expected, whole.probabilityOfRefine(f), 0.0);
            assertEquals(expected, split.probabilityOfRefine(f), 0.0);
        }
    }

    @Test
    void compiledQueriesAllocateNothing() throws Exception {
        Instances data = SyntheticData.instances(FeatureSet.PAPER, 3000, 0.05, 11);
        CompiledJ48Backend compiled = CompiledJ48Backend.compile(train(data, ""), new Instances(data, 0));
        assertSame(compiled, compiled.copyForThread());
        double[][] inputs = probes(data, FeatureSchema.of(FeatureSet.PAPER), 1024, 1);
        long allocated = QueryAllocation.overAMillionQueries(compiled, inputs);
        // 1e6 queries: anything per query would be >= 16 MB; allow a little for the JIT and the bean itself.
        assertTrue(allocated < 200_000, "allocated " + allocated + " bytes over 1e6 queries");
    }

    @Test
    void wekaBackendCopiesAreIndependent() throws Exception {
        Instances data = SyntheticData.instances(FeatureSet.PAPER, 2000, 0.05, 2);
        WekaBackend weka = new WekaBackend(train(data, ""), new Instances(data, 0));
        RefineClassifier copy = weka.copyForThread();
        assertTrue(copy != weka);
        for (double[] f : probes(data, FeatureSchema.of(FeatureSet.PAPER), 500, 4)) {
            assertEquals(weka.probabilityOfRefine(f), copy.probabilityOfRefine(f), 0.0);
        }
        assertEquals(13, weka.featureCount());
    }
}
