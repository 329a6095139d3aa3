package org.lass.model;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotNull;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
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
        assertEquals(FeatureSet.PAPER, model.info().featureSet());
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
}
