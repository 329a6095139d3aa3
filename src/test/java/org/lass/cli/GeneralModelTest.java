package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.io.JsonText;
import org.lass.model.CompiledTreesBackend;
import org.lass.model.ModelFile;
import org.lass.model.ModelInfo;
import org.lass.model.ModelTarget;
import org.lass.model.Provenance;
import org.lass.model.RefineClassifier;

import org.lass.features.FeatureSet;
import org.lass.render.ImageSettings;
import org.lass.render.LabelSettings;
import org.lass.render.Outputs;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.render.TrainingSettings;
import org.lass.sampling.Policies;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.training.RenderDefaults;

/**
 * The {@code train} command (the ARFFs it reads are made by typed training renders): with several ARFFs (one model of several scenes, an even split of the instances,
 * mismatched data refused), {@code train --report}, a score target read from the ARFF, and the shipped
 * general model on a render.
 */
class GeneralModelTest {
    static final String GLASS = MainTest.PROJECT.resolve("scenes/glass.sc").toString();
    static final ImageSettings TINY = Jobs.image(32, 24, 0, 2);

    @TempDir
    static Path shared;
    static Path edgesArff;
    static Path glassArff;

    @TempDir
    Path folder;

    @BeforeAll
    static void renderArffs() {
        edgesArff = arff(MainTest.EDGES, "edges", FeatureSet.CONTEXT, 0.05, "reptree");
        glassArff = arff(GLASS, "glass", FeatureSet.CONTEXT, 0.05, "reptree");
    }

    /** A training render's ARFF ({@code --train --arff}, 2 folds), typed: its features, label threshold and classifier. */
    static Path arff(String scene, String name, FeatureSet features, double threshold, String classifier) {
        Path arff = shared.resolve(name + ".arff.gz");
        JobRun.of(RenderJob.of(Path.of(scene)).withImage(TINY)
            .withPolicy(new PolicyChoice.Train(shared.resolve(name + ".model"), null))
            .withLabels(LabelSettings.DEFAULT.withThreshold(threshold))
            .withTraining(new TrainingSettings(classifier, 2, RenderDefaults.SEED, RenderDefaults.BALANCE, null, false,
                null, features)).withOutputs(new Outputs(null, null, null, null, arff))).result();
        return arff;
    }

    @SuppressWarnings("unchecked")
    static Map<String, Object> report(Path model) throws IOException {
        return JsonText.readObject(Files.readString(model.resolveSibling(model.getFileName() + ".json")));
    }

    @Test
    void severalArffsTrainOneModelOfAllTheirScenesWithAnEvenSplit() throws IOException {
        Path model = folder.resolve("both.model");
        CliRun r = MainTest.run("train", edgesArff.toString(), glassArff.toString(), "-o", model.toString(),
            "--classifier", "reptree", "--max-instances", "2000");
        assertEquals(0, r.code(), r.err());
        ModelInfo info = ModelFile.load(model).info();
        List<Provenance.TrainingScene> scenes = info.provenance().trainingScenes();
        assertEquals(2, scenes.size());
        assertEquals(MainTest.EDGES, scenes.get(0).scene());
        assertEquals(GLASS, scenes.get(1).scene());
        assertTrue(info.provenance().trainingScene().startsWith("general: 2 scenes (edges.sc, glass.sc)"), info.provenance().trainingScene());
        assertEquals(64, info.provenance().trainingSceneSha256().length());
        // 32x24 pixels, 5 nodes each at aa 0 2: 3840 instances a scene, of which each keeps half of 2000.
        assertEquals(2 * 3840, info.provenance().instancesNo() + info.provenance().instancesYes());
        List<Map<String, Object>> inputs = (List<Map<String, Object>>) report(model).get("inputs");
        assertEquals(2, inputs.size());
        for (Map<String, Object> in : inputs) {
            long kept = ((Number) in.get("keptNo")).longValue() + ((Number) in.get("keptYes")).longValue();
            assertEquals(1000, kept, in.toString());
            assertEquals(3840, ((Number) in.get("no")).longValue() + ((Number) in.get("yes")).longValue());
        }
        // A plain fit: no cross-validation unless --report asks.
        assertNull(info.provenance().crossValidation());
        assertFalse(report(model).containsKey("crossValidation") && report(model).get("crossValidation") != null);
        assertFalse(r.out().contains("Cross-validation"), r.out());

        Path reported = folder.resolve("reported.model");
        CliRun withReport = MainTest.run("train", edgesArff.toString(), glassArff.toString(), "-o",
            reported.toString(), "--classifier", "reptree", "--max-instances", "2000", "--report", "--folds", "3");
        assertEquals(0, withReport.code(), withReport.err());
        assertTrue(withReport.out().contains("Cross-validation (3 folds"), withReport.out());
        Map<String, Object> cv = (Map<String, Object>) report(reported).get("crossValidation");
        assertNotNull(cv);
        assertEquals(3, ((Number) cv.get("folds")).intValue());
        assertNotNull(ModelFile.load(reported).info().provenance().crossValidation().get("f1"));
    }

    @Test
    void arffsWithOtherLabelsOrFeaturesAreRefusedNamingBothFiles() {
        Path other = arff(GLASS, "glass-t0.1", FeatureSet.CONTEXT, 0.1, "reptree");
        CliRun r = MainTest.run("train", edgesArff.toString(), other.toString(), "-o",
            folder.resolve("x.model").toString());
        assertEquals(2, r.code(), r.err());
        assertEquals(1, r.err().strip().lines().count(), r.err());
        assertTrue(r.err().contains(other.toString()) && r.err().contains(edgesArff.toString())
            && r.err().contains("threshold: 0.1 against 0.05"), r.err());
        assertFalse(Files.exists(folder.resolve("x.model")));

        Path extended = arff(GLASS, "glass-extended", FeatureSet.EXTENDED, 0.05, null);
        CliRun features = MainTest.run("train", edgesArff.toString(), extended.toString(), "-o",
            folder.resolve("y.model").toString());
        assertEquals(2, features.code(), features.err());
        assertTrue(features.err().contains(extended.toString()) && features.err().contains("different attributes"),
            features.err());
        assertFalse(Files.exists(folder.resolve("y.model")));
    }

    @Test
    void theShippedGeneralModelRendersWithFewerSamplesThanFullDepth() throws IOException {
        Path general = MainTest.PROJECT.resolve("models/general-context-reptree-t0.05.model");
        ModelInfo info = ModelFile.load(general).info();
        assertEquals(7, info.provenance().trainingScenes().size());
        RenderJob gumbo = Jobs.of("gumbo_teapot.sc").withImage(Jobs.image(96, 54, 0, 2));
        Path full = folder.resolve("full.png");
        JobRun fullRun = JobRun.of(gumbo.withPolicy(Jobs.policy(Policies.FULL)).withOutputs(Jobs.writing(full)));
        JobRun adaptive = JobRun.of(gumbo.withPolicy(new PolicyChoice.Learned(general, null, null))
            .withOutputs(Outputs.NONE.withReference(full)));
        // Measured: 9.209 of 18.552 samples per pixel (0.50) at 44.22 dB.
        adaptive.assertFewerSamplesAtPsnr("GeneralModelTest", fullRun, 0.6, 41);
    }

    /**
     * A training render with a score target, then {@code lass train} on its score ARFF, which reads its
     * target from the header: the train command's report names the regression.
     */
    @Test
    void scoreTargetFromRenderToTrain() throws Exception {
        Path arff = folder.resolve("s.arff");
        Path first = folder.resolve("s.model");
        // The training render, typed (render --train MODEL --target score --classifier reptree --folds 3 --arff FILE).
        JobRun.of(Jobs.of("edges.sc").withImage(Jobs.image(32, 24, 0, 2)).withPolicy(new PolicyChoice.Train(first, null))
            .withTraining(new TrainingSettings("reptree", 3, RenderDefaults.SEED, RenderDefaults.BALANCE, null, false,
                ModelTarget.SCORE, null)).withOutputs(new Outputs(null, null, null, null, arff))).result();
        assertTrue(Files.readString(arff).contains("@attribute label_score numeric"));
        ModelFile model = ModelFile.load(first);
        assertEquals(ModelTarget.SCORE, model.labels().target());
        RefineClassifier backend = model.backend(true);
        assertInstanceOf(CompiledTreesBackend.class, backend);
        assertTrue(backend.predictsScore());

        Path second = folder.resolve("t.model");
        CliRun r = CliRun.of("train", arff.toString(), "-o", second.toString(), "--classifier", "boost", "--balance",
            "error", "--folds", "3", "--report");
        r.ok();
        assertTrue(r.out().contains("regression of the label score"), r.out());
        ModelFile boosted = ModelFile.load(second);
        assertEquals(ModelTarget.SCORE, boosted.target());
        // AdditiveRegression stops before its 20 iterations once the residuals stop improving.
        assertTrue(boosted.backend(true).describe().matches("compiled AdditiveRegression score \\(\\d+ trees, \\d+ nodes\\)"),
            boosted.backend(true).describe());
    }
}
