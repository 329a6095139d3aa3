package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.lass.testkit.Args.concat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.io.JsonText;
import org.lass.model.ModelFile;
import org.lass.model.ModelInfo;
import org.lass.model.Provenance;

/**
 * {@code train} with several ARFFs (one model of several scenes, an even split of the instances,
 * mismatched data refused), {@code train --report}, and the shipped general model on a render.
 */
class GeneralModelTest {
    static final String GLASS = LassRenderTest.GLASS;
    static final String[] TINY = {"-resolution", "32", "24", "-aa", "0", "2", "-v", "0"};
    static final String[] LABELS = {"--features", "context", "--threshold", "0.05", "--classifier", "reptree",
        "--folds", "2"};

    @TempDir
    static Path shared;
    static Path edgesArff;
    static Path glassArff;

    @TempDir
    Path folder;

    @BeforeAll
    static void renderArffs() {
        edgesArff = arff(MainTest.EDGES, "edges", LABELS);
        glassArff = arff(GLASS, "glass", LABELS);
    }

    static Path arff(String scene, String name, String... labels) {
        Path arff = shared.resolve(name + ".arff.gz");
        CliRun r = MainTest.run(concat(concat(new String[] {"render", scene,
            "--train", shared.resolve(name + ".model").toString(), "--arff", arff.toString()}, TINY), labels));
        assertEquals(0, r.code(), r.err());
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
        Path other = arff(GLASS, "glass-t0.1", "--features", "context", "--threshold", "0.1", "--classifier", "reptree",
            "--folds", "2");
        CliRun r = MainTest.run("train", edgesArff.toString(), other.toString(), "-o",
            folder.resolve("x.model").toString());
        assertEquals(2, r.code(), r.err());
        assertEquals(1, r.err().strip().lines().count(), r.err());
        assertTrue(r.err().contains(other.toString()) && r.err().contains(edgesArff.toString())
            && r.err().contains("threshold: 0.1 against 0.05"), r.err());
        assertFalse(Files.exists(folder.resolve("x.model")));

        Path extended = arff(GLASS, "glass-extended", "--features", "extended", "--threshold", "0.05", "--folds", "2");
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
        String gumbo = MainTest.PROJECT.resolve("scenes/gumbo_teapot.sc").toString();
        String[] size = {"-resolution", "96", "54", "-aa", "0", "2", "-v", "0"};
        Path full = folder.resolve("full.png");
        CliRun fullRun = MainTest.run(concat(new String[] {"render", gumbo, "--policy", "full", "-o",
            full.toString()}, size));
        assertEquals(0, fullRun.code(), fullRun.err());
        CliRun adaptive = MainTest.run(concat(new String[] {"render", gumbo, "--adaptive",
            general.toString(), "--reference", full.toString()}, size));
        assertEquals(0, adaptive.code(), adaptive.err());
        // Measured: 9.209 of 18.552 samples per pixel (0.50) at 44.22 dB.
        LassRenderTest.assertFewerSamplesAtPsnr("GeneralModelTest", adaptive, fullRun, 0.6, 41);
    }
}
