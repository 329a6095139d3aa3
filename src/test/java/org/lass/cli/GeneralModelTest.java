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
import org.lass.render.Checks;
import org.lass.render.TrainingSettings;
import org.lass.sampling.Policies;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.testkit.ProjectDir;
import org.lass.training.ArffSample;
import org.lass.training.ArffSet;
import org.lass.training.Balance;
import org.lass.training.RenderDefaults;
import org.lass.training.Trainer;
import org.lass.training.TrainerOptions;
import org.lass.training.TrainingResult;

/**
 * Training of general models, typed (what {@code lass train} calls; its flags are {@code MainTest}'s):
 * several ARFFs made by typed training renders (one model of several scenes, an even split of the
 * instances, mismatched data refused), cross-validation on request, a score target read from the
 * ARFF, and the shipped general model on a render.
 */
class GeneralModelTest {
    static final String EDGES = ProjectDir.resolve("scenes/edges.sc").toString();
    static final String GLASS = ProjectDir.resolve("scenes/glass.sc").toString();
    static final ImageSettings TINY = Jobs.image(32, 24, 0, 2);

    @TempDir
    static Path shared;
    static Path edgesArff;
    static Path glassArff;

    @TempDir
    Path folder;

    @BeforeAll
    static void renderArffs() {
        edgesArff = arff(EDGES, "edges", FeatureSet.CONTEXT, 0.05, "reptree");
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

    /**
     * What {@code lass train ARFFS -o MODEL} does with these options, typed: the target read from the
     * first ARFF's header, the options checked against it (the command's own checks of its flags are
     * {@code MainTest}'s), one model of all the ARFFs.
     */
    static TrainingResult train(List<Path> arffs, Path model, String classifier, int maxInstances, Balance balance,
        int folds, boolean report) throws IOException {
        TrainerOptions options = Checks.trainerOptions(classifier, folds, RenderDefaults.SEED, maxInstances, balance, false,
            RenderDefaults.CUTOFF, ArffSample.targetOf(arffs.get(0)));
        options.crossValidate = report;
        return Trainer.trainFromArffs(arffs, model, options, null);
    }

    @SuppressWarnings("unchecked")
    static Map<String, Object> report(Path model) throws IOException {
        return JsonText.readObject(Files.readString(model.resolveSibling(model.getFileName() + ".json")));
    }

    @Test
    void severalArffsTrainOneModelOfAllTheirScenesWithAnEvenSplit() throws IOException {
        Path model = folder.resolve("both.model");
        // lass train EDGES GLASS -o both.model --classifier reptree --max-instances 2000
        TrainingResult plain = train(List.of(edgesArff, glassArff), model, "reptree", 2000, RenderDefaults.BALANCE,
            RenderDefaults.FOLDS, false);
        ModelInfo info = ModelFile.load(model).info();
        List<Provenance.TrainingScene> scenes = info.provenance().trainingScenes();
        assertEquals(2, scenes.size());
        assertEquals(EDGES, scenes.get(0).scene());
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
        assertFalse(plain.report().toText().contains("Cross-validation"), plain.report().toText());

        Path reported = folder.resolve("reported.model");
        // ... --report --folds 3
        String withReport = train(List.of(edgesArff, glassArff), reported, "reptree", 2000, RenderDefaults.BALANCE, 3,
            true).report().toText();
        assertTrue(withReport.contains("Cross-validation (3 folds"), withReport);
        Map<String, Object> cv = (Map<String, Object>) report(reported).get("crossValidation");
        assertNotNull(cv);
        assertEquals(3, ((Number) cv.get("folds")).intValue());
        assertNotNull(ModelFile.load(reported).info().provenance().crossValidation().get("f1"));
    }

    /**
     * ARFFs that mean different things are refused before training, in one line naming both files
     * ({@code lass train} makes it a usage error, exit 2, with no model written: {@code MainTest}'s table).
     */
    @Test
    void arffsWithOtherLabelsOrFeaturesAreRefusedNamingBothFiles() throws IOException {
        Path other = arff(GLASS, "glass-t0.1", FeatureSet.CONTEXT, 0.1, "reptree");
        String threshold = ArffSet.firstMismatch(List.of(edgesArff, other));
        assertNotNull(threshold);
        assertEquals(1, threshold.lines().count(), threshold);
        assertTrue(threshold.contains(other.toString()) && threshold.contains(edgesArff.toString())
            && threshold.contains("threshold: 0.1 against 0.05"), threshold);

        Path extended = arff(GLASS, "glass-extended", FeatureSet.EXTENDED, 0.05, null);
        String features = ArffSet.firstMismatch(List.of(edgesArff, extended));
        assertNotNull(features);
        assertEquals(1, features.lines().count(), features);
        assertTrue(features.contains(extended.toString()) && features.contains("different attributes"), features);
    }

    @Test
    void theShippedGeneralModelRendersWithFewerSamplesThanFullDepth() throws IOException {
        Path general = ProjectDir.resolve("models/general-context-reptree-t0.05.model");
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
        // lass train s.arff -o t.model --classifier boost --balance error --folds 3 --report
        String report = train(List.of(arff), second, "boost", RenderDefaults.TRAIN_MAX_INSTANCES, Balance.ERROR, 3, true)
            .report().toText();
        assertTrue(report.contains("regression of the label score"), report);
        ModelFile boosted = ModelFile.load(second);
        assertEquals(ModelTarget.SCORE, boosted.target());
        // AdditiveRegression stops before its 20 iterations once the residuals stop improving.
        assertTrue(boosted.backend(true).describe().matches("compiled AdditiveRegression score \\(\\d+ trees, \\d+ nodes\\)"),
            boosted.backend(true).describe());
    }
}
