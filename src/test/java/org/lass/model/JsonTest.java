package org.lass.model;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

class JsonTest {
    @Test
    void roundTripKeepsValuesAndOrder() {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("s", "quote \" backslash \\ newline \n tab \t unicode \u0001 é");
        m.put("i", 42L);
        m.put("d", 0.1);
        m.put("neg", -1.5e-7);
        m.put("whole", 3.0);
        m.put("t", true);
        m.put("f", false);
        m.put("n", null);
        m.put("list", new ArrayList<>(Arrays.asList(1L, "two", null, 3.25)));
        Map<String, Object> inner = new LinkedHashMap<>();
        inner.put("k", List.of(Map.of("x", 1L)));
        m.put("inner", inner);
        m.put("empty", new LinkedHashMap<>());
        m.put("emptyList", new ArrayList<>());
        for (String text : new String[] {Json.write(m), Json.writeCompact(m)}) {
            Map<String, Object> back = Json.parseObject(text);
            assertEquals(m, back, text);
            assertEquals(new ArrayList<>(m.keySet()), new ArrayList<>(back.keySet()));
        }
        assertTrue(!Json.writeCompact(m).contains("\n"));
    }

    @Test
    void nonFiniteNumbersBecomeNull() {
        assertEquals("[null, null]", Json.write(List.of(Double.NaN, Double.POSITIVE_INFINITY)));
    }

    @Test
    void badTextGivesClearErrors() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Json.parse("{\"a\": 1,"));
        assertTrue(e.getMessage().startsWith("JSON:"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> Json.parse("[1 2]"));
        assertThrows(IllegalArgumentException.class, () -> Json.parse("{\"a\" 1}"));
        assertThrows(IllegalArgumentException.class, () -> Json.parse("tru"));
        assertThrows(IllegalArgumentException.class, () -> Json.parse("\"open"));
        assertThrows(IllegalArgumentException.class, () -> Json.parse("1 2"));
        assertThrows(IllegalArgumentException.class, () -> Json.parseObject("[1]"));
    }
}
