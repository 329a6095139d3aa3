package org.lass.model;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;

import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;

/** ModelInfo's two parts, and its JSON: one flat object in the order every model file has used. */
class ModelInfoTest {
    private static ModelInfo full() {
        return ModelInfo.builder().featureSet(FeatureSet.CONTEXT).labelKind(LabelKind.MSE).target(ModelTarget.SCORE)
            .aaDepths(-1, 2).threshold(0.02).levelScale(2.0).cutoff(0.3).cutoffSpread(0.1).classifier("a.B", "-x")
            .trainingScene("s", "h").trainingScenes(List.of(new Provenance.TrainingScene("a", "b", "c", 1L, 2L)))
            .instances(3L, 4L).crossValidation(Map.of("k", 1.5)).wekaVersion("3.8").createdAt("now")
            .origin(Provenance.ORIGIN_TRAINED).build();
    }

    @Test
    void theBuilderFillsBothParts() {
        ModelInfo info = full();
        ModelLabelSettings labels = info.labels();
        assertEquals(FeatureSet.CONTEXT, labels.featureSet());
        assertEquals(ModelTarget.SCORE, labels.target());
        assertEquals(-1, labels.aaMinDepth());
        assertEquals(0.1, labels.cutoffSpread());
        Provenance provenance = info.provenance();
        assertEquals("a.B", provenance.classifierClass());
        assertEquals(List.of(new Provenance.TrainingScene("a", "b", "c", 1L, 2L)), provenance.trainingScenes());
        assertEquals(Provenance.ORIGIN_TRAINED, provenance.origin());
        assertEquals("B -x", provenance.classifierText());
        assertEquals("J48", ModelInfo.builder().classifier("weka.classifiers.trees.J48", "").build().provenance().classifierText());
        assertEquals(info, info.toBuilder().build());
    }

    @Test
    void theJsonIsFlatAndInItsFixedOrder() {
        assertEquals("{\"formatVersion\": 1, \"origin\": \"lass-trainer\", \"featureSet\": \"context\", \"labelKind\": \"mse\","
            + " \"target\": \"score\", \"aaMinDepth\": -1, \"aaMaxDepth\": 2, \"threshold\": 0.02, \"levelScale\": 2.0,"
            + " \"cutoff\": 0.3, \"cutoffSpread\": 0.1, \"classifierClass\": \"a.B\", \"classifierOptions\": \"-x\","
            + " \"trainingScene\": \"s\", \"trainingSceneSha256\": \"h\", \"trainingScenes\": [{\"scene\": \"a\","
            + " \"sha256\": \"b\", \"arff\": \"c\", \"instancesNo\": 1, \"instancesYes\": 2}], \"instancesNo\": 3,"
            + " \"instancesYes\": 4, \"crossValidation\": {\"k\": 1.5}, \"wekaVersion\": \"3.8\", \"createdAt\": \"now\"}",
            full().toCompactJson());
        assertEquals(full(), ModelInfo.fromJson(full().toJson()));
    }

    @Test
    void fieldsAddedLaterAreLeftOutWhileUnknownAndReadTheirDefaults() {
        ModelInfo old = ModelInfo.fromJson("{\"formatVersion\": 1, \"featureSet\": \"paper\", \"threshold\": 0.1}");
        assertEquals(LabelRule.PAPER_LEVEL_SCALE, old.labels().levelScale());
        assertEquals(0.0, old.labels().cutoffSpread());
        assertNull(old.labels().cutoff());
        assertEquals(List.of("origin", "labelKind", "target", "aaMinDepth", "aaMaxDepth", "classifierClass",
            "classifierOptions", "trainingScene", "trainingSceneSha256", "instancesNo", "instancesYes", "crossValidation",
            "wekaVersion", "createdAt"), old.unknownFields());
    }

    @Test
    void badValuesAreRefusedNamingTheField() {
        assertEquals("metadata has no formatVersion",
            assertThrows(IllegalArgumentException.class, () -> ModelInfo.fromJson("{}")).getMessage());
        assertEquals("metadata field cutoff is not a number in [0, 1]", assertThrows(IllegalArgumentException.class,
            () -> ModelInfo.fromJson("{\"formatVersion\": 1, \"cutoff\": 2}")).getMessage());
        assertEquals("metadata field levelScale is not a positive number", assertThrows(IllegalArgumentException.class,
            () -> ModelInfo.fromJson("{\"formatVersion\": 1, \"levelScale\": -1}")).getMessage());
    }
}
