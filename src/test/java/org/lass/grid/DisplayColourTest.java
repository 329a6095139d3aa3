package org.lass.grid;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class DisplayColourTest {
    @Test
    void tableFollowsTheExactTransform() {
        double worst = 0;
        for (int i = 0; i <= 200_000; i++) {
            float v = i / 100_000f;
            worst = Math.max(worst, Math.abs(DisplayColour.encodeFast(v) - DisplayColour.encode(v)));
        }
        assertTrue(worst < 2e-4, "largest difference " + worst);
    }

    @Test
    void nonFiniteAndOutOfRangeValuesAreDefined() {
        assertEquals(0f, DisplayColour.encodeFast(Float.NaN));
        assertEquals(0f, DisplayColour.encodeFast(Float.NEGATIVE_INFINITY));
        assertEquals(1f, DisplayColour.encodeFast(Float.POSITIVE_INFINITY));
        assertEquals(0f, DisplayColour.encodeFast(-3f));
        assertEquals(1f, DisplayColour.encodeFast(7f));
        assertEquals(DisplayColour.encode(1f), DisplayColour.encodeFast(0.9999999f), 2e-4);
    }
}
