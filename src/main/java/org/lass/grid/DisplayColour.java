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

    private static final int TABLE_SIZE = 4096;
    private static final float[] TABLE = new float[TABLE_SIZE + 2];

    static {
        for (int i = 0; i <= TABLE_SIZE; i++) {
            TABLE[i] = encode((float) i / TABLE_SIZE);
        }
        TABLE[TABLE_SIZE + 1] = 1f;
    }

    /** The 8-bit value of a display-referred value in [0, 1]: rounded half up, clamped to 0..255. */
    public static int to8Bit(float unit) {
        int v = (int) (unit * 255f + 0.5);
        return v < 0 ? 0 : Math.min(v, 255);
    }

    /**
     * {@link #encode} through a 4096-step table with linear interpolation, for the per-node
     * features where twelve {@code Math.pow} calls per decision would cost more than the model;
     * within 2e-4 of {@link #encode}. Labels and metrics use the exact {@link #encode}.
     */
    public static float encodeFast(float linear) {
        if (!(linear > 0f)) {
            return 0f;
        }
        if (linear >= 1f) {
            return 1f;
        }
        float x = linear * TABLE_SIZE;
        int i = (int) x;
        float t = x - i;
        return TABLE[i] + t * (TABLE[i + 1] - TABLE[i]);
    }

    public static boolean isFinite(float r, float g, float b) {
        return Float.isFinite(r) && Float.isFinite(g) && Float.isFinite(b);
    }
}
