package org.lass.bench;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.concurrent.TimeUnit;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.model.CompiledJ48Backend;
import org.lass.model.ModelFile;
import org.lass.model.RefineClassifier;
import org.lass.model.WekaBackend;
import org.lass.model.WekaSchema;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;
import weka.classifiers.trees.J48;
import weka.core.DenseInstance;
import weka.core.Instances;

/**
 * Nanoseconds per refine query: a J48 tree through Weka's {@code distributionForInstance} against
 * the same tree compiled with Janino. The tree is a shipped model when {@code model} names one, or
 * one trained here on synthetic node features with a known rule.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
public class QueryBenchmark {
    /** Path of a lass model file holding a J48, or "synthetic". */
    @Param("synthetic")
    public String model;

    private RefineClassifier weka;
    private RefineClassifier compiled;
    private double[][] inputs;
    private int next;

    @Setup
    public void setUp() throws Exception {
        J48 tree;
        Instances header;
        FeatureSchema schema;
        if ("synthetic".equals(model)) {
            schema = FeatureSchema.of(FeatureSet.EXTENDED);
            header = WekaSchema.header(schema);
            Instances data = new Instances(header, 20_000);
            Random random = new Random(7);
            for (int i = 0; i < 20_000; i++) {
                double[] v = randomFeatures(schema, random);
                boolean refine = v[17] > 0.08 * (1 + v[0]) || (v[13] < 0.5 && v[17] > 0.02) || v[16] > 0.3;
                double[] row = new double[schema.size() + 1];
                System.arraycopy(v, 0, row, 0, v.length);
                row[schema.size()] = refine ^ random.nextDouble() < 0.03 ? 1 : 0;
                data.add(new DenseInstance(1, row));
            }
            tree = new J48();
            tree.buildClassifier(data);
        } else {
            ModelFile file = ModelFile.load(Path.of(model));
            if (!(file.classifier() instanceof J48 j48)) {
                throw new IllegalArgumentException(model + " does not hold a J48 tree");
            }
            tree = j48;
            header = file.header();
            schema = file.schema();
        }
        weka = new WekaBackend(tree, header).copyForThread();
        compiled = CompiledJ48Backend.compile(tree, header).copyForThread();
        Random random = new Random(11);
        List<double[]> list = new ArrayList<>();
        for (int i = 0; i < 4096; i++) {
            list.add(randomFeatures(schema, random));
        }
        inputs = list.toArray(new double[0][]);
    }

    static double[] randomFeatures(FeatureSchema schema, Random random) {
        double[] v = new double[schema.size()];
        v[0] = random.nextInt(2);
        double base = random.nextDouble();
        for (int i = 1; i <= 12; i++) {
            v[i] = Math.min(1, Math.max(0, base + (random.nextDouble() - 0.5) * (random.nextDouble() < 0.2 ? 0.8 : 0.05)));
        }
        if (schema.featureSet() == FeatureSet.EXTENDED) {
            v[13] = random.nextDouble() < 0.9 ? 1 : 0;
            v[14] = v[13] == 1 && random.nextDouble() < 0.95 ? 1 : 0;
            v[15] = 1 - random.nextDouble() * random.nextDouble();
            v[16] = random.nextDouble() * random.nextDouble();
            double maxDiff = 0;
            for (int a = 0; a < 4; a++) {
                for (int b = a + 1; b < 4; b++) {
                    double d = 0;
                    for (int c = 0; c < 3; c++) {
                        d += Math.abs(v[1 + 3 * a + c] - v[1 + 3 * b + c]);
                    }
                    maxDiff = Math.max(maxDiff, d);
                }
            }
            v[17] = maxDiff;
            v[18] = random.nextDouble() < 0.9 ? 4 : random.nextInt(5);
        }
        return v;
    }

    @Benchmark
    public double wekaDistributionForInstance() {
        double[] x = inputs[next++ & 4095];
        return weka.probabilityOfRefine(x);
    }

    @Benchmark
    public double compiledTree() {
        double[] x = inputs[next++ & 4095];
        return compiled.probabilityOfRefine(x);
    }
}
