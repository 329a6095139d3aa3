package org.lass.grid;

import org.sunflow.image.Color;

/**
 * Display-referred colour: Sunflow's gamma-encoded value of a linear channel, clamped to [0, 1],
 * which is what lands in an 8-bit image. Non-finite input maps to a defined value (NaN to 0,
 * +infinity to 1, -infinity to 0) so that no NaN reaches features, labels or metrics.
 */
public final class DisplayColour {
    private DisplayColour() {
    }

    public static float encode(float linear) {
        if (Float.isNaN(linear)) {
            return 0f;
        }
        if (linear == Float.POSITIVE_INFINITY) {
            return 1f;
        }
        if (linear <= 0f) {
            return 0f;
        }
        float v = Color.NATIVE_SPACE.gammaCorrect(linear);
        return v >= 1f ? 1f : (v > 0f ? v : 0f);
    }

    public static boolean isFinite(float r, float g, float b) {
        return Float.isFinite(r) && Float.isFinite(g) && Float.isFinite(b);
    }
}
