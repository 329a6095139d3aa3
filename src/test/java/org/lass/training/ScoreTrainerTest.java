package org.lass.training;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.model.CompiledTreesBackend;
import org.lass.model.ModelFile;
import org.lass.model.ModelInfo;
import org.lass.model.ModelTarget;
import org.lass.model.RefineClassifier;
import org.lass.model.SyntheticData;
import weka.classifiers.meta.AdditiveRegression;
import weka.classifiers.trees.M5P;
import weka.classifiers.trees.REPTree;
import weka.classifiers.trees.RandomForest;
import weka.core.Instances;

/** Score ARFFs, regression models, the new classifier names and error weights. */
class ScoreTrainerTest {
    static final double T = 0.1;

    @TempDir
    Path dir;

    /** {@code n} synthetic instances through the writer with the given target (same features and rule either way). */
    private Path arff(String name, ModelTarget target, int n, LabelKind kind) throws Exception {
        Path file = dir.resolve(name);
        FeatureSchema schema = FeatureSchema.of(FeatureSet.PAPER);
        Random random = new Random(21);
        ModelInfo info = ModelInfo.builder().labelKind(kind).aaDepths(0, 2).threshold(T).build();
        try (ArffStreamWriter w = new ArffStreamWriter(file, schema, info, target)) {
            for (int i = 0; i < n; i++) {
                double[] f = SyntheticData.features(schema, random);
                double score = SyntheticData.score(f, 0.02, random);
                w.write(f, score, score > T);
            }
        }
        return file;
    }

    private static TrainerOptions quick(String classifier) {
        TrainerOptions o = new TrainerOptions();
        o.classifier = classifier;
        o.folds = 4;
        return o;
    }

    @Test
    void scoreArffIsPlainWekaArffWithNumericTarget() throws Exception {
        Path file = arff("s.arff", ModelTarget.SCORE, 200, LabelKind.MSE);
        String text = Files.readString(file);
        assertTrue(text.contains("@attribute label_score numeric"), text);
        assertTrue(text.contains("\"target\": \"score\""), text);
        Instances read = new Instances(Files.newBufferedReader(file));
        assertTrue(read.attribute(read.numAttributes() - 1).isNumeric());
        assertEquals(200, read.numInstances());
        try (ArffStreamWriter w = new ArffStreamWriter(dir.resolve("x.arff"), FeatureSchema.of(FeatureSet.PAPER), null,
            ModelTarget.SCORE)) {
            double[] f = new double[13];
            assertThrows(IllegalStateException.class, () -> w.write(f, true));
            assertThrows(IllegalArgumentException.class, () -> w.write(f, -1, false));
            assertThrows(IllegalArgumentException.class, () -> w.write(f, Double.NaN, false));
            w.abort();
        }
    }

    @ParameterizedTest
    @ValueSource(strings = {"reptree", "rf", "boost", "m5p", "rf -I 5 -depth 6 -num-slots 1"})
    void trainsScoreModelsWithRegressionAndThresholdFigures(String classifier) throws Exception {
        Path data = arff("s.arff.gz", ModelTarget.SCORE, 4000, LabelKind.MEAN);
        Path out = dir.resolve("s.model");
        TrainingResult r = Trainer.trainFromArff(data, out, quick(classifier), null);
        TrainingReport report = r.report();
        assertEquals("score", report.target());
        assertNotNull(report.regression());
        // A constant model scores 0; trees approximate |a - b| + |c - d| with axis-parallel cuts only.
        assertTrue(report.regression().correlation() > 0.45, "correlation " + report.regression().correlation());
        assertTrue(report.regression().rmse() > 0 && report.regression().mae() > 0);
        assertEquals(T, report.cv().cutoff());
        // Better at T than refining everything (F1 = 2p / (1 + p) for a refine share p).
        double share = (double) report.countsYes() / (report.countsYes() + report.countsNo());
        assertTrue(report.cv().f1() > 2 * share / (1 + share) + 0.05, "F1 at T " + report.cv().f1() + " share " + share);
        assertEquals(5, report.cv().byCutoff().size());
        assertTrue(report.modelSize().containsKey("serializedBytes"));
        String text = report.toText();
        assertTrue(text.contains("correlation") && text.contains("refine when predicted score >= 0.1 = T"), text);

        ModelFile model = ModelFile.load(out);
        assertEquals(ModelTarget.SCORE, model.labels().target());
        assertEquals(ModelTarget.SCORE, model.target());
        assertNotNull(model.info().provenance().crossValidation().get("rmse"));
        RefineClassifier fast = model.backend(true);
        assertTrue(fast.predictsScore());
        RefineClassifier weka = model.backend(false);
        assertTrue(weka.predictsScore());
        if (!classifier.equals("m5p")) {
            assertInstanceOf(CompiledTreesBackend.class, fast, fast.describe());
            assertTrue(report.modelSize().containsKey("treeSize"), report.modelSize().toString());
        } else {
            assertInstanceOf(M5P.class, model.classifier());
            assertTrue(report.modelSize().containsKey("rules"));
        }
        Random random = new Random(3);
        for (int i = 0; i < 2000; i++) {
            double[] f = SyntheticData.features(FeatureSchema.of(FeatureSet.PAPER), random);
            double p = fast.probabilityOfRefine(f);
            assertEquals(weka.probabilityOfRefine(f), p, 0.0);
            assertTrue(p >= 0);
        }
    }

    @Test
    void shortNamesHaveFixedDefaultsAndPickTheRightKind() {
        assertInstanceOf(REPTree.class, ClassifierSpec.parse("reptree", ModelTarget.SCORE).template());
        assertEquals(20.0, ((REPTree) ClassifierSpec.parse("reptree").template()).getMinNum());
        assertEquals(5.0, ((REPTree) ClassifierSpec.parse("reptree -M 5").template()).getMinNum());
        RandomForest rf = (RandomForest) ClassifierSpec.parse("rf", ModelTarget.SCORE).template();
        assertEquals(10, rf.getNumIterations());
        assertEquals(8, rf.getMaxDepth());
        assertInstanceOf(AdditiveRegression.class, ClassifierSpec.parse("boost", ModelTarget.SCORE).template());
        assertInstanceOf(weka.classifiers.meta.LogitBoost.class, ClassifierSpec.parse("boost", ModelTarget.CLASS).template());
        assertInstanceOf(M5P.class, ClassifierSpec.parse("m5p", ModelTarget.SCORE).template());
    }

    @Test
    void refusesAClassifierThatCannotLearnTheTarget() throws Exception {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
            () -> ClassifierSpec.parse("j48", ModelTarget.SCORE));
        assertTrue(e.getMessage().contains("predicts a class") && e.getMessage().contains("--target class"), e.getMessage());
        e = assertThrows(IllegalArgumentException.class, () -> ClassifierSpec.parse("m5p", ModelTarget.CLASS));
        assertTrue(e.getMessage().contains("predicts a number") && e.getMessage().contains("--target score"), e.getMessage());
        Path scores = arff("s.arff", ModelTarget.SCORE, 300, LabelKind.MEAN);
        e = assertThrows(IllegalArgumentException.class,
            () -> Trainer.trainFromArff(scores, dir.resolve("a.model"), quick("nb"), null));
        assertTrue(e.getMessage().contains("label score"), e.getMessage());
        Path classes = arff("c.arff", ModelTarget.CLASS, 300, LabelKind.MEAN);
        e = assertThrows(IllegalArgumentException.class,
            () -> Trainer.trainFromArff(classes, dir.resolve("b.model"), quick("m5p"), null));
        assertTrue(e.getMessage().contains("class 'refine'"), e.getMessage());
        TrainerOptions error = quick("j48");
        error.balance = Balance.ERROR;
        e = assertThrows(IllegalArgumentException.class, () -> Trainer.trainFromArff(classes, dir.resolve("c.model"), error, null));
        assertTrue(e.getMessage().contains("score ARFF"), e.getMessage());
        TrainerOptions cost = quick("reptree");
        cost.balance = Balance.COST;
        e = assertThrows(IllegalArgumentException.class, () -> Trainer.trainFromArff(scores, dir.resolve("d.model"), cost, null));
        assertTrue(e.getMessage().contains("balance cost needs a class target"), e.getMessage());
        assertNull(null);
    }

    @Test
    void classTargetReptreeAndForestCompile() throws Exception {
        Path classes = arff("c.arff", ModelTarget.CLASS, 3000, LabelKind.MEAN);
        for (String c : new String[] {"reptree", "rf -I 6 -depth 8 -num-slots 1"}) {
            TrainingResult r = Trainer.trainFromArff(classes, dir.resolve("c.model"), quick(c), null);
            assertEquals("class", r.report().target());
            RefineClassifier compiled = r.model().backend(true);
            assertInstanceOf(CompiledTreesBackend.class, compiled);
            assertTrue(!compiled.predictsScore());
            assertEquals(ModelTarget.CLASS, ModelFile.load(dir.resolve("c.model")).info().labels().target());
        }
    }

    @Test
    void errorWeightsFollowAreaAndSquaredErrorWithMeanOneAndAFloor() {
        assertEquals(0.04, ErrorWeights.raw(LabelKind.MSE, 0, 0.04), 0.0);
        assertEquals(0.01, ErrorWeights.raw(LabelKind.MSE, 1, 0.04), 1e-18);
        assertEquals(0.01, ErrorWeights.raw(LabelKind.MEAN, 0, 0.3), 1e-15);
        assertEquals(0.01 / 16, ErrorWeights.raw(LabelKind.MEAN, 2, 0.3), 1e-15);
        double[] raw = {0, 0, 1, 3};
        double[] base = {1, 1, 1, 1};
        double[] w = ErrorWeights.normalised(raw, base);
        double mean = (w[0] + w[1] + w[2] + w[3]) / 4;
        assertEquals(1, mean, 1e-12);
        assertTrue(w[0] > 0 && w[0] == w[1] && w[3] > 2.9 * w[2]);
        double[] flat = ErrorWeights.normalised(new double[] {0, 0}, new double[] {1, 3});
        assertEquals(1, flat[0], 0.0);
    }

    @Test
    void errorWeightingTrainsAndKeepsHonestFigures() throws Exception {
        Path data = arff("e.arff", ModelTarget.SCORE, 4000, LabelKind.MSE);
        TrainerOptions o = quick("reptree");
        o.balance = Balance.ERROR;
        TrainingResult r = Trainer.trainFromArff(data, dir.resolve("e.model"), o, null);
        assertTrue(r.report().options().contains("balance=error"));
        assertTrue(r.report().regression().correlation() > 0.2, "correlation " + r.report().regression().correlation());
        // Training weights: mean 1 relative to the loaded weights, larger for large-error level-0 nodes.
        Labels labels = new Labels(ModelTarget.SCORE, T, LabelKind.MSE, 1.0);
        Instances loaded = ArffSample.load(data, 400_000, 1, FeatureSet.PAPER, T).data();
        Instances weighted = BalancedBuild.reweighted(loaded, Balance.ERROR, labels);
        double sum = 0;
        double maxLevel0 = 0;
        double minWeight = Double.MAX_VALUE;
        for (int i = 0; i < weighted.numInstances(); i++) {
            sum += weighted.instance(i).weight();
            minWeight = Math.min(minWeight, weighted.instance(i).weight());
            if (weighted.instance(i).value(0) == 0) {
                maxLevel0 = Math.max(maxLevel0, weighted.instance(i).weight());
            }
        }
        assertEquals(weighted.numInstances(), sum, 1e-6 * sum);
        assertTrue(minWeight > 0 && maxLevel0 > 10, "min " + minWeight + " max " + maxLevel0);
    }

    @Test
    void scoreLoadingKeepsInformativeNodesAndSamplesTheRest() throws Exception {
        Path data = arff("l.arff", ModelTarget.SCORE, 5000, LabelKind.MEAN);
        LoadedData all = ArffSample.load(data, 400_000, 1, null, T);
        LoadedData some = ArffSample.load(data, 1500, 1, null, T);
        assertEquals(all.totalYes(), some.totalYes());
        assertEquals(all.totalNo(), some.totalNo());
        assertEquals(1500, some.data().numInstances());
        assertEquals(all.totalYes(), some.keptYes(), "every node above T is kept");
        double total = 0;
        for (int i = 0; i < some.data().numInstances(); i++) {
            total += some.data().instance(i).weight();
        }
        assertEquals(5000, total, 1e-6);
        assertThrows(IllegalArgumentException.class, () -> ArffSample.load(data, 1000, 1, null));
    }
}
