package org.lass.metrics;

/**
 * The colour ramp of lass's heatmaps: dark purple through red and orange to pale yellow, chosen by
 * hand so that luminance rises steadily along the ramp (so it reads correctly in grey too).
 */
final class ColourRamp {
    /** Control points (position, r, g, b); colours in between are interpolated linearly. */
    private static final double[][] RAMP = {
        {0.00, 0.00, 0.00, 0.02},
        {0.20, 0.20, 0.04, 0.38},
        {0.40, 0.50, 0.12, 0.42},
        {0.60, 0.80, 0.26, 0.26},
        {0.80, 0.97, 0.56, 0.06},
        {1.00, 0.98, 0.98, 0.62},
    };

    private ColourRamp() {
    }

    /** The packed RGB colour of the ramp at {@code t}, clamped to [0, 1] (NaN is 0). */
    static int rgb(double t) {
        double u = Double.isNaN(t) ? 0 : Math.max(0, Math.min(1, t));
        int segment = 1;
        while (segment < RAMP.length - 1 && u > RAMP[segment][0]) {
            segment++;
        }
        double[] lo = RAMP[segment - 1];
        double[] hi = RAMP[segment];
        double f = (u - lo[0]) / (hi[0] - lo[0]);
        int r = channel(lo[1] + f * (hi[1] - lo[1]));
        int g = channel(lo[2] + f * (hi[2] - lo[2]));
        int b = channel(lo[3] + f * (hi[3] - lo[3]));
        return (r << 16) | (g << 8) | b;
    }

    private static int channel(double unit) {
        return (int) Math.round(Math.max(0, Math.min(1, unit)) * 255);
    }
}
