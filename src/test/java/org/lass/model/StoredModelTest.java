package org.lass.model;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.zip.ZipFile;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;

/** A model saved by an earlier build must keep loading and predicting exactly the same. */
class StoredModelTest {
    @Test
    void storedModelStillLoadsAndPredictsTheSame() throws Exception {
        var modelUrl = StoredModelTest.class.getResource("/models/" + StoredModelGenerator.MODEL);
        var expectedUrl = StoredModelTest.class.getResource("/models/" + StoredModelGenerator.EXPECTED);
        assertNotNull(modelUrl, "stored model missing from test resources");
        assertNotNull(expectedUrl, "expected predictions missing from test resources");
        ModelFile model = ModelFile.load(Path.of(modelUrl.toURI()));
        assertEquals(FeatureSet.PAPER, model.labels().featureSet());
        model.checkFits(0, 2, FeatureSet.PAPER, LabelKind.MEAN, 0.1);
        List<String> lines = Files.readAllLines(Path.of(expectedUrl.toURI())).stream().filter(l -> !l.startsWith("#")).toList();
        double[][] probes = StoredModelGenerator.probes();
        assertEquals(probes.length, lines.size());
        RefineClassifier weka = model.backend(false);
        RefineClassifier compiled = model.backend(true);
        assertInstanceOf(CompiledJ48Backend.class, compiled);
        for (int i = 0; i < probes.length; i++) {
            double expected = Double.parseDouble(lines.get(i));
            assertEquals(expected, weka.probabilityOfRefine(probes[i]), 0.0, "probe " + i);
            assertEquals(expected, compiled.probabilityOfRefine(probes[i]), 0.0, "probe " + i);
        }
    }

    /**
     * ModelInfo is written as one flat object whatever types hold it (label settings, provenance):
     * every model the project ships, and the stored test model, re-saved gives its info.json back
     * byte for byte (but for the target, which files older than the field gain on loading).
     */
    @Test
    void shippedModelsKeepTheirInfoJsonWhenSavedAgain(@TempDir Path dir) throws Exception {
        List<Path> models;
        try (var files = Files.list(org.lass.testkit.ProjectDir.resolve("models"))) {
            models = new java.util.ArrayList<>(files.filter(f -> f.toString().endsWith(".model")).sorted().toList());
        }
        models.add(Path.of(StoredModelTest.class.getResource("/models/" + StoredModelGenerator.MODEL).toURI()));
        assertTrue(models.size() > 10, "the shipped models were not found: " + models);
        for (Path model : models) {
            Path again = ModelFile.load(model).save(dir.resolve("again.model")).path();
            String before = infoJson(model);
            String after = infoJson(again);
            if (!before.contains("\"target\"")) {
                after = after.replace("\n  \"target\": \"class\",", "");
            }
            assertEquals(before, after, model.toString());
        }
    }

    private static String infoJson(Path model) throws IOException {
        try (ZipFile zip = new ZipFile(model.toFile())) {
            return new String(zip.getInputStream(zip.getEntry(ModelFile.ENTRY_INFO)).readAllBytes(),
                java.nio.charset.StandardCharsets.UTF_8);
        }
    }
}
