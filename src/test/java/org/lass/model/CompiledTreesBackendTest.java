package org.lass.model;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import weka.classifiers.AbstractClassifier;
import weka.classifiers.Classifier;
import weka.classifiers.meta.AdditiveRegression;
import weka.classifiers.trees.REPTree;
import weka.classifiers.trees.RandomForest;
import weka.core.DenseInstance;
import weka.core.Instance;
import weka.core.Instances;
import weka.core.Utils;

/** Compiled REPTree, RandomForest and AdditiveRegression against Weka's own answers, bit for bit. */
class CompiledTreesBackendTest {
    private static Classifier train(String className, String options, Instances data) throws Exception {
        Classifier c = AbstractClassifier.forName(className, Utils.splitOptions(options));
        c.buildClassifier(data);
        return c;
    }

    /** Synthetic scores; class data are the same nodes labelled "score > 0.05" (a quarter or so refine). */
    private static Instances data(String target, FeatureSet set, int n, long seed) {
        Instances scores = SyntheticData.scoreInstances(set, n, 0.05, seed);
        if (target.equals("score")) {
            return scores;
        }
        Instances classes = WekaSchema.header(FeatureSchema.of(set));
        for (int i = 0; i < scores.numInstances(); i++) {
            double[] v = scores.instance(i).toDoubleArray();
            v[v.length - 1] = v[v.length - 1] > 0.05 ? 1 : 0;
            classes.add(new DenseInstance(1.0, v));
        }
        return classes;
    }

    /** Every split point of the compiled trees, per attribute. */
    private static void splits(WekaTrees.Node n, List<double[]> out) {
        if (n instanceof WekaTrees.Split s) {
            out.add(new double[] {s.attribute(), s.splitPoint()});
            splits(s.below(), out);
            splits(s.atOrAbove(), out);
        }
    }

    /**
     * Random inputs; a third with values copied from training rows; a third with one or more
     * features exactly at a split point or the doubles either side of it.
     */
    static double[][] probes(Classifier c, Instances data, int n, long seed) {
        FeatureSchema schema = FeatureSchema.of(WekaSchema.featureSetOf(data));
        List<double[]> points = new ArrayList<>();
        for (WekaTrees.Node t : WekaTrees.read(c, new Instances(data, 0)).trees()) {
            splits(t, points);
        }
        Random random = new Random(seed);
        double[][] out = new double[n][];
        for (int i = 0; i < n; i++) {
            double[] f = SyntheticData.features(schema, random);
            if (i % 3 == 1) {
                double[] row = data.instance(random.nextInt(data.numInstances())).toDoubleArray();
                for (int k = 0; k < f.length; k++) {
                    if (random.nextBoolean()) {
                        f[k] = row[k];
                    }
                }
            } else if (i % 3 == 2 && !points.isEmpty()) {
                for (int k = 1 + random.nextInt(3); k > 0; k--) {
                    double[] p = points.get(random.nextInt(points.size()));
                    int side = random.nextInt(3);
                    f[(int) p[0]] = side == 0 ? p[1] : side == 1 ? Math.nextDown(p[1]) : Math.nextUp(p[1]);
                }
            }
            out[i] = f;
        }
        return out;
    }

    /** Weka's own answer: P(yes) from distributionForInstance, or classifyInstance for a numeric class. */
    static double weka(Classifier c, Instances header, double[] f) throws Exception {
        double[] v = new double[header.numAttributes()];
        System.arraycopy(f, 0, v, 0, f.length);
        v[f.length] = Utils.missingValue();
        Instance x = new DenseInstance(1.0, v);
        x.setDataset(header);
        return header.classAttribute().isNumeric() ? c.classifyInstance(x) : c.distributionForInstance(x)[1];
    }

    @ParameterizedTest(name = "{0} {1} {2}")
    @CsvSource(delimiter = '|', value = {
        "weka.classifiers.trees.REPTree|class|-M 20",
        "weka.classifiers.trees.REPTree|score|-M 20",
        "weka.classifiers.trees.REPTree|class|-P -M 1",
        "weka.classifiers.trees.REPTree|score|-P -M 1 -V 0.0001",
        "weka.classifiers.trees.REPTree|score|-M 5 -L 4",
        "weka.classifiers.trees.REPTree|class|-M 2 -I 1.0",
        "weka.classifiers.trees.RandomForest|class|-I 12 -depth 10 -num-slots 1",
        "weka.classifiers.trees.RandomForest|score|-I 12 -depth 10 -num-slots 1",
        "weka.classifiers.trees.RandomForest|class|-I 7 -M 1 -U -num-slots 1",
        "weka.classifiers.trees.RandomForest|score|-I 7 -M 1 -U -num-slots 1",
        "weka.classifiers.trees.RandomForest|class|-I 5 -K 3 -B -num-slots 1",
        "weka.classifiers.meta.AdditiveRegression|score|-S 0.5 -I 15 -W weka.classifiers.trees.REPTree -- -M 20 -L 5",
        "weka.classifiers.meta.AdditiveRegression|score|-S 1.0 -I 6 -W weka.classifiers.trees.REPTree -- -P -M 2",
    })
    void compiledEqualsWekaBitForBit(String className, String target, String options) throws Exception {
        FeatureSet set = options.contains("-B") ? FeatureSet.EXTENDED : FeatureSet.PAPER;
        Instances data = data(target, set, 3000, 17);
        Classifier c = train(className, options, data);
        Instances header = new Instances(data, 0);
        CompiledTreesBackend compiled = CompiledTreesBackend.compile(c, header);
        WekaBackend weka = new WekaBackend(c, header);
        assertEquals(target.equals("score"), compiled.predictsScore());
        assertEquals(compiled.predictsScore(), weka.predictsScore());
        java.util.Set<Double> distinct = new java.util.HashSet<>();
        for (double[] f : probes(c, data, 6000, 5)) {
            double expected = weka(c, header, f);
            double actual = compiled.predict(f);
            assertEquals(expected, actual, 0.0, () -> className + " " + options + ": weka " + expected + " compiled " + actual);
            assertEquals(weka.probabilityOfRefine(f), compiled.probabilityOfRefine(f), 0.0);
            distinct.add(actual);
        }
        assertTrue(compiled.treeNodes() > compiled.treeCount(), "want real trees, not single leaves");
        assertTrue(distinct.size() >= 2, "the probes should reach several leaves, got " + distinct);
    }

    @Test
    void largeModelsAreSplitIntoMethodsAndGroupsAndStillAgree() throws Exception {
        Instances data = data("class", FeatureSet.PAPER, 8000, 3);
        Random random = new Random(8);
        for (int i = 0; i < data.numInstances(); i++) {
            double[] v = data.instance(i).toDoubleArray();
            boolean above = v[1] > 0.5 + 0.45 * Math.sin(60 * v[2]);
            data.instance(i).setClassValue(above ^ random.nextDouble() < 0.1 ? 1 : 0);
        }
        Classifier forest = train("weka.classifiers.trees.RandomForest", "-I 9 -M 1 -num-slots 1", data);
        Instances header = new Instances(data, 0);
        CompiledTreesBackend whole = CompiledTreesBackend.compile(forest, header);
        CompiledTreesBackend split = CompiledTreesBackend.compile(forest, header, 30, 4);
        assertTrue(whole.treeNodes() > 3000, "want big trees, got " + whole.treeNodes());
        assertTrue(split.source().contains("m40(f)") && split.source().contains("gs1_8("), "expected many methods");
        for (double[] f : probes(forest, data, 4000, 9)) {
            double expected = weka(forest, header, f);
            assertEquals(expected, whole.predict(f), 0.0);
            assertEquals(expected, split.predict(f), 0.0);
        }
        Instances scores = data("score", FeatureSet.PAPER, 4000, 4);
        Classifier boost = train("weka.classifiers.meta.AdditiveRegression",
            "-S 0.3 -I 11 -W weka.classifiers.trees.REPTree -- -P -M 1", scores);
        Instances scoreHeader = new Instances(scores, 0);
        CompiledTreesBackend grouped = CompiledTreesBackend.compile(boost, scoreHeader, 25, 3);
        assertTrue(grouped.source().contains("gp_9("), "expected group methods");
        assertEquals(11, grouped.treeCount());
        for (double[] f : probes(boost, scores, 4000, 2)) {
            assertEquals(weka(boost, scoreHeader, f), grouped.predict(f), 0.0);
        }
    }

    @Test
    void modelFileBackendIsCompiledAndNamesItsSize() throws Exception {
        Instances data = data("score", FeatureSet.PAPER, 2000, 6);
        Classifier forest = train("weka.classifiers.trees.RandomForest", "-I 4 -depth 6 -num-slots 1", data);
        ModelInfo info = ModelInfo.builder().featureSet(FeatureSet.PAPER).build();
        ModelFile model = ModelFile.of(forest, new Instances(data, 0), info);
        assertEquals(ModelTarget.SCORE, model.target());
        RefineClassifier compiled = model.backend(true);
        assertInstanceOf(CompiledTreesBackend.class, compiled);
        assertTrue(compiled.predictsScore());
        assertTrue(compiled.describe().matches("compiled RandomForest score \\(4 trees, \\d+ nodes\\)"), compiled.describe());
        RefineClassifier weka = model.backend(false);
        assertInstanceOf(WekaBackend.class, weka);
        assertTrue(weka.predictsScore());
        Classifier rep = train("weka.classifiers.trees.REPTree", "-M 20", data("class", FeatureSet.PAPER, 2000, 6));
        RefineClassifier classTree = ModelFile.of(rep, new Instances(data("class", FeatureSet.PAPER, 1, 1), 0), info).backend(true);
        assertFalse(classTree.predictsScore());
        assertTrue(classTree.describe().matches("compiled REPTree \\(\\d+ nodes\\)"), classTree.describe());
    }

    @Test
    void compiledQueriesAllocateNothing() throws Exception {
        Instances data = data("class", FeatureSet.PAPER, 3000, 11);
        Classifier forest = train("weka.classifiers.trees.RandomForest", "-I 10 -depth 8 -num-slots 1", data);
        CompiledTreesBackend compiled = CompiledTreesBackend.compile(forest, new Instances(data, 0));
        assertSame(compiled, compiled.copyForThread());
        double[][] inputs = probes(forest, data, 1024, 1);
        long allocated = QueryAllocation.overAMillionQueries(compiled, inputs);
        assertTrue(allocated < 200_000, "allocated " + allocated + " bytes over 1e6 queries");
    }
}
