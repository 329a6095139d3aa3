package org.lass.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.model.ModelInfo;
import org.lass.model.ModelTarget;

class JsonTextTest {
    @Test
    void mapsRoundTripWithValuesAndOrder() {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("s", "quote \" backslash \\ newline \n tab \t unicode \u0001 é");
        m.put("i", 42);
        m.put("d", 0.1);
        m.put("neg", -1.5e-7);
        m.put("whole", 3.0);
        m.put("t", true);
        m.put("n", null);
        m.put("list", new ArrayList<>(Arrays.asList(1, "two", null, 3.25)));
        m.put("inner", new LinkedHashMap<>(Map.of("k", List.of(Map.of("x", 1)))));
        for (String text : new String[] {JsonText.write(m), JsonText.writeCompact(m)}) {
            Map<String, Object> back = JsonText.readObject(text);
            assertEquals(m, back, text);
            assertEquals(new ArrayList<>(m.keySet()), new ArrayList<>(back.keySet()));
        }
        assertTrue(!JsonText.writeCompact(m).contains("\n"));
        assertTrue(JsonText.write(m).contains("\n  \"i\": 42,\n"), JsonText.write(m));
    }

    @Test
    void nonFiniteNumbersBecomeNull() {
        assertEquals("[null, null, 1.5]", JsonText.writeCompact(List.of(Double.NaN, Double.POSITIVE_INFINITY, 1.5)));
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("a", 1);
        m.put("b", List.of());
        m.put("c", Map.of());
        assertEquals("{\"a\": 1, \"b\": [], \"c\": {}}", JsonText.writeCompact(m));
    }

    @Test
    void modelInfoRoundTripsAndNamesBadFields() {
        ModelInfo info = ModelInfo.builder().featureSet(FeatureSet.CONTEXT).labelKind(LabelKind.MSE)
            .target(ModelTarget.SCORE).aaDepths(0, 2).threshold(0.05).levelScale(2.0).cutoff(0.4)
            .classifier("weka.classifiers.trees.REPTree", "-M 20").instances(10L, 5L)
            .crossValidation(new LinkedHashMap<>(Map.of("f1", 0.5))).build();
        ModelInfo back = ModelInfo.fromJson(info.toJson());
        assertEquals(info, back);
        assertEquals(FeatureSet.CONTEXT, back.labels().featureSet());
        assertEquals(0.4, back.labels().cutoff());
        String text = info.toJson();
        assertTrue(text.startsWith("{\n  \"formatVersion\": 1,\n  \"origin\": null,\n  \"featureSet\": \"context\","), text);
        assertTrue(ModelInfo.builder().build().toJson().indexOf("levelScale") < 0, "absent level scale is left out");

        IllegalArgumentException string = assertThrows(IllegalArgumentException.class,
            () -> ModelInfo.fromJson(text.replace("\"threshold\": 0.05", "\"threshold\": \"0.05\"")));
        assertTrue(string.getMessage().contains("threshold"), string.getMessage());
        IllegalArgumentException fraction = assertThrows(IllegalArgumentException.class,
            () -> ModelInfo.fromJson(text.replace("\"aaMaxDepth\": 2", "\"aaMaxDepth\": 2.5")));
        assertTrue(fraction.getMessage().contains("aaMaxDepth"), fraction.getMessage());
        assertEquals("metadata field cutoff is not a number in [0, 1]", assertThrows(IllegalArgumentException.class,
            () -> ModelInfo.fromJson(text.replace("\"cutoff\": 0.4", "\"cutoff\": 4.0"))).getMessage());
        assertEquals("metadata has no formatVersion", assertThrows(IllegalArgumentException.class,
            () -> ModelInfo.fromJson("{}")).getMessage());
        IllegalArgumentException set = assertThrows(IllegalArgumentException.class,
            () -> ModelInfo.fromJson(text.replace("\"context\"", "\"nonsense\"")));
        assertTrue(set.getMessage().contains("nonsense"), set.getMessage());
        assertThrows(IllegalArgumentException.class, () -> ModelInfo.fromJson("{\"formatVersion\": 1,"));
    }
}
