package org.lass.training;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.model.ConstantClassifier;
import org.lass.io.JsonText;
import org.lass.model.ModelFile;
import org.lass.model.ModelInfo;
import org.lass.model.RefineClassifier;
import org.lass.model.SyntheticData;
import weka.classifiers.bayes.NaiveBayes;
import weka.classifiers.meta.CostSensitiveClassifier;
import weka.classifiers.trees.J48;
import weka.core.Instances;

class TrainerTest {
    @TempDir
    Path dir;

    /** Writes {@code n} synthetic instances (about a tenth refine) through the ARFF writer. */
    private Path arff(String name, FeatureSet set, int n, double noise, boolean allNo) throws Exception {
        Path file = dir.resolve(name);
        FeatureSchema schema = FeatureSchema.of(set);
        Random random = new Random(21);
        ModelInfo info = ModelInfo.builder().labelKind(LabelKind.MEAN).aaDepths(0, 2).threshold(0.1).build();
        try (ArffStreamWriter w = new ArffStreamWriter(file, schema, info)) {
            for (int i = 0; i < n; i++) {
                double[] f = SyntheticData.features(schema, random);
                w.write(f, !allNo && SyntheticData.refine(f, noise, random));
            }
        }
        return file;
    }

    private static TrainerOptions quick() {
        TrainerOptions o = new TrainerOptions();
        o.folds = 5;
        o.gridConfidence = new double[] {0.1, 0.25};
        o.gridMinLeaf = new int[] {2, 25};
        return o;
    }

    @Test
    void sameSeedGivesIdenticalFigures() throws Exception {
        Path data = arff("r.arff.gz", FeatureSet.PAPER, 2000, 0.05, false);
        TrainingResult a;
        TrainerOptions oneThread = quick();
        oneThread.threads = 1;
        TrainerOptions twoThreads = quick();
        twoThreads.threads = 2;
        a = Trainer.trainFromArff(data, dir.resolve("a.model"), twoThreads, null);
        TrainingResult b = Trainer.trainFromArff(data, dir.resolve("b.model"), oneThread, null);
        assertEquals(JsonText.write(a.report().cv()), JsonText.write(b.report().cv()));
        assertEquals(JsonText.write(a.report().selection()), JsonText.write(b.report().selection()));
        // Better than refining everything (F1 = 2p / (1 + p) for a refine share p).
        double share = (double) a.report().countsYes() / (a.report().countsYes() + a.report().countsNo());
        assertTrue(a.report().cv().f1() > 2 * share / (1 + share) + 0.05, "F1 " + a.report().cv().f1() + " share " + share);
        assertTrue(a.report().cv().kappa() > 0.1, "kappa " + a.report().cv().kappa());
        TrainerOptions other = quick();
        other.seed = 2;
        TrainingResult c = Trainer.trainFromArff(data, dir.resolve("c.model"), other, null);
        assertTrue(c.report().cv().f1() != a.report().cv().f1() || c.report().cv().kappa() != a.report().cv().kappa(),
            "another seed should give other folds");
    }

    @Test
    void writesModelAndReportWithMetadata() throws Exception {
        Path data = arff("m.arff", FeatureSet.EXTENDED, 2000, 0.05, false);
        ModelInfo partial = ModelInfo.builder().trainingScene("scenes/s.sc", "deadbeef").build();
        Path out = dir.resolve("m.model");
        TrainingResult r = Trainer.trainFromArff(data, out, quick(), partial);
        ModelFile loaded = ModelFile.load(out);
        assertEquals(FeatureSet.EXTENDED, loaded.info().labels().featureSet());
        assertEquals(Integer.valueOf(2), loaded.info().labels().aaMaxDepth());
        assertEquals("deadbeef", loaded.info().provenance().trainingSceneSha256());
        assertEquals(r.report().countsYes(), loaded.info().provenance().instancesYes().longValue());
        assertNotNull(loaded.info().provenance().crossValidation().get("f1"));
        assertInstanceOf(J48.class, loaded.classifier());
        Map<String, Object> json = JsonText.readObject(Files.readString(dir.resolve("m.model.json")));
        assertEquals(out.toString(), json.get("model"));
        // The report sets the accuracy beside a model that never refines (the share of "no"): the class imbalance.
        double never = r.report().cv().neverRefineAccuracy();
        assertEquals((double) r.report().countsNo() / (r.report().countsNo() + r.report().countsYes()), never, 0.05);
        assertTrue(r.report().modelSize().containsKey("treeSize"));
        loaded.checkFits(0, 2, FeatureSet.EXTENDED, LabelKind.MEAN, 0.1);

        ModelInfo contradicting = ModelInfo.builder().aaDepths(0, 3).build();
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
            () -> Trainer.trainFromArff(data, dir.resolve("x.model"), quick(), contradicting));
        assertTrue(e.getMessage().contains("aaMaxDepth"), e.getMessage());
    }

    @Test
    void chosenTreeIsNeverLargerThanTheDefault() throws Exception {
        for (double noise : new double[] {0.0, 0.15}) {
            Path data = arff("g" + noise + ".arff", FeatureSet.PAPER, 2000, noise, false);
            TrainerOptions o = new TrainerOptions();
            o.folds = 2;
            o.gridFolds = 2;
            TrainingResult r = Trainer.trainFromArff(data, dir.resolve("g" + noise + ".model"), o, null);
            J48Selection s = r.report().selection();
            assertNotNull(s);
            assertEquals(24, s.rows().size(), "the 4 x 6 grid holds the default");
            assertTrue(s.chosenTreeSize() <= s.defaultTreeSize(), s.toString());
            J48 tree = (J48) r.model().classifier();
            assertEquals(s.chosenTreeSize(), (int) tree.measureTreeSize());
            J48 reference = ClassifierSpec.j48(0.25, 2);
            reference.buildClassifier(BalancedBuild.reweighted(ArffSample.load(data, 400_000, 1, null).data(), Balance.WEIGHT));
            assertEquals((int) reference.measureTreeSize(), s.defaultTreeSize());
            assertTrue(tree.measureTreeSize() <= reference.measureTreeSize());
        }
    }

    @Test
    void subsamplingKeepsAllPositivesAndBoundsTheCount() throws Exception {
        Path data = arff("s.arff", FeatureSet.PAPER, 5000, 0.0, false);
        LoadedData all = ArffSample.load(data, 400_000, 1, null);
        LoadedData some = ArffSample.load(data, 1500, 1, null);
        assertEquals(all.totalYes(), some.totalYes());
        assertEquals(all.totalYes(), some.keptYes());
        assertTrue(all.totalYes() > 100 && all.totalYes() < 1500, "positives: " + all.totalYes());
        assertEquals(1500, some.data().numInstances());
        assertEquals(1500 - some.keptYes(), some.keptNo());
        double[] w = BalancedBuild.classWeights(some.data());
        assertEquals(some.totalNo(), w[0], 1e-6, "kept negatives stand for all negatives");
        assertEquals(some.totalYes(), w[1], 1e-6);
        LoadedData again = ArffSample.load(data, 1500, 1, null);
        for (int i = 0; i < some.data().numInstances(); i++) {
            assertEquals(some.data().instance(i).toString(), again.data().instance(i).toString());
        }
        TrainerOptions o = quick();
        o.maxInstances = 1500;
        o.selectJ48 = false;
        TrainingReport r = Trainer.trainFromArff(data, dir.resolve("s.model"), o, null).report();
        assertEquals(some.keptNo(), r.keptNo());
        assertEquals(all.totalNo(), r.countsNo());
    }

    @Test
    void classifierSpecs() throws Exception {
        assertInstanceOf(J48.class, ClassifierSpec.parse("j48").template());
        assertTrue(ClassifierSpec.parse("j48").plainJ48());
        J48 custom = (J48) ClassifierSpec.parse("j48 -C 0.1 -M 7").template();
        assertEquals(7, custom.getMinNumObj());
        assertTrue(!ClassifierSpec.parse("j48 -M 7").plainJ48());
        assertInstanceOf(NaiveBayes.class, ClassifierSpec.parse("nb").template());
        assertInstanceOf(weka.classifiers.functions.Logistic.class,
            ClassifierSpec.parse("weka.classifiers.functions.Logistic -R 1e-8").template());
        IllegalArgumentException unknown = assertThrows(IllegalArgumentException.class,
            () -> ClassifierSpec.parse("weka.classifiers.trees.NoSuchTree"));
        assertTrue(unknown.getMessage().contains("unknown classifier 'weka.classifiers.trees.NoSuchTree'"), unknown.getMessage());
        IllegalArgumentException notClassifier = assertThrows(IllegalArgumentException.class,
            () -> ClassifierSpec.parse("java.lang.String"));
        assertTrue(notClassifier.getMessage().contains("not a Weka classifier"));
        IllegalArgumentException bad = assertThrows(IllegalArgumentException.class, () -> ClassifierSpec.parse("j48 -Q 3 -Z"));
        assertTrue(bad.getMessage().contains("bad options for weka.classifiers.trees.J48"), bad.getMessage());
        assertTrue(bad.getMessage().contains("-Z"), bad.getMessage());
        TrainerOptions o = new TrainerOptions();
        o.classifier = "forest";
        Path data = arff("c.arff", FeatureSet.PAPER, 100, 0, false);
        assertThrows(IllegalArgumentException.class, () -> Trainer.trainFromArff(data, dir.resolve("c.model"), o, null));
    }

    @Test
    void naiveBayesAndCostBalanceWork() throws Exception {
        Path data = arff("nb.arff", FeatureSet.PAPER, 2000, 0.05, false);
        TrainerOptions o = quick();
        o.classifier = "nb";
        TrainingReport nb = Trainer.trainFromArff(data, dir.resolve("nb.model"), o, null).report();
        assertEquals(13L * 2 * 2 + 13 + 2, nb.modelSize().get("parameters"));
        assertNull(nb.selection());
        TrainerOptions cost = quick();
        cost.balance = Balance.COST;
        TrainingResult r = Trainer.trainFromArff(data, dir.resolve("cost.model"), cost, null);
        assertInstanceOf(CostSensitiveClassifier.class, r.model().classifier());
        RefineClassifier compiled = ModelFile.load(dir.resolve("cost.model")).backend(true);
        assertTrue(compiled.describe().startsWith("compiled J48"), compiled.describe());
        RefineClassifier weka = ModelFile.load(dir.resolve("cost.model")).backend(false);
        Random random = new Random(1);
        for (int i = 0; i < 1000; i++) {
            double[] f = SyntheticData.features(FeatureSchema.of(FeatureSet.PAPER), random);
            assertEquals(weka.probabilityOfRefine(f), compiled.probabilityOfRefine(f), 0.0);
        }
    }

    @Test
    void singleClassDataGiveANeverRefineModelWithAWarning() throws Exception {
        Path data = arff("flat.arff", FeatureSet.PAPER, 300, 0, true);
        TrainingResult r = Trainer.trainFromArff(data, dir.resolve("flat.model"), quick(), null);
        assertInstanceOf(ConstantClassifier.class, r.model().classifier());
        assertTrue(r.report().warnings().stream().anyMatch(w -> w.contains("never refines")), r.report().warnings().toString());
        assertNull(r.report().cv());
        RefineClassifier backend = ModelFile.load(dir.resolve("flat.model")).backend(true);
        assertEquals(0.0, backend.probabilityOfRefine(new double[13]));
    }

    @Test
    void noDataOrNoArffIsAClearError() throws Exception {
        Path empty = arff("empty.arff", FeatureSet.PAPER, 0, 0, false);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
            () -> Trainer.trainFromArff(empty, dir.resolve("e.model"), quick(), null));
        assertTrue(e.getMessage().startsWith("ARFF ") && e.getMessage().contains("holds no instances"), e.getMessage());
        java.io.IOException missing = assertThrows(java.io.IOException.class,
            () -> Trainer.trainFromArff(dir.resolve("missing.arff"), dir.resolve("e.model"), quick(), null));
        assertTrue(missing.getMessage().startsWith("ARFF file not found: "), missing.getMessage());
        Path iris = dir.resolve("iris.arff");
        Files.writeString(iris, "@relation iris\n@attribute a numeric\n@attribute class {x,y}\n@data\n1,x\n");
        IllegalArgumentException notLass = assertThrows(IllegalArgumentException.class,
            () -> Trainer.trainFromArff(iris, dir.resolve("e.model"), quick(), null));
        assertTrue(notLass.getMessage().contains("is not a lass ARFF"), notLass.getMessage());
    }

    @Test
    void optionsHaveDefaultsAndValidate() {
        TrainerOptions o = new TrainerOptions();
        assertEquals("j48", o.classifier, o.toString());
        assertTrue(o.selectJ48, o.toString());
        assertEquals(10, o.folds, o.toString());
        assertEquals(1, o.seed, o.toString());
        o.validate();
        o.folds = 1;
        assertThrows(IllegalArgumentException.class, o::validate);
        TrainerOptions c = new TrainerOptions();
        c.cutoffs = new double[] {0.5, 1.5};
        assertTrue(assertThrows(IllegalArgumentException.class, c::validate).getMessage().contains("1.5"));
        TrainerOptions g = new TrainerOptions();
        g.gridConfidence = new double[] {0.9};
        assertThrows(IllegalArgumentException.class, g::validate);
        assertEquals(Balance.COST, Balance.parse("cost"));
        assertThrows(IllegalArgumentException.class, () -> Balance.parse("magic"));
    }
}
