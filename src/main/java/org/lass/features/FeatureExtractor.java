package org.lass.features;

import org.lass.grid.DisplayColour;
import org.lass.grid.Node;
import org.lass.grid.SampleGrid;

/**
 * Computes a node's features from its four corner samples (and, for the context set, the samples
 * a context-ordered refiner has traced before the decision: see {@link ContextFeatures}), into a
 * caller-owned array (no allocation). Colours are the grid's display colours, encoded once per
 * sample by {@link DisplayColour#encodeFast} (the display transform through a table: the features
 * are a function of the samples that training and rendering compute alike). Every value written
 * is finite: non-finite radiance is mapped by the encoding and the object-space features are
 * bounded.
 */
public final class FeatureExtractor {
    private final FeatureSchema schema;

    public FeatureExtractor(FeatureSchema schema) {
        this.schema = schema;
    }

    public FeatureSchema schema() {
        return schema;
    }

    /** Fills {@code out[0 .. schema.size())}; returns the number of non-finite corner colours seen. */
    public int extract(Node node, double[] out) {
        SampleGrid g = node.grid;
        int c00 = node.corner00();
        int c01 = node.corner01();
        int c10 = node.corner10();
        int c11 = node.corner11();
        out[0] = node.level;
        int nonFinite = 0;
        nonFinite += putColour(g, c00, out, 1);
        nonFinite += putColour(g, c01, out, 4);
        nonFinite += putColour(g, c10, out, 7);
        nonFinite += putColour(g, c11, out, 10);
        if (schema.featureSet() != FeatureSet.PAPER) {
            boolean sameInstance = g.instance[c00] == g.instance[c01] && g.instance[c00] == g.instance[c10]
                && g.instance[c00] == g.instance[c11];
            boolean sameShader = g.shader[c00] == g.shader[c01] && g.shader[c00] == g.shader[c10]
                && g.shader[c00] == g.shader[c11];
            out[13] = sameInstance ? 1 : 0;
            out[14] = sameShader ? 1 : 0;
            float minDot = Math.min(Math.min(dot(g, c00, c01), dot(g, c00, c10)),
                Math.min(Math.min(dot(g, c00, c11), dot(g, c01, c10)), Math.min(dot(g, c01, c11), dot(g, c10, c11))));
            out[15] = clamp(minDot, -3, 3);
            float contrast = Math.max(Math.max(contrast(g, c00, c01), contrast(g, c00, c10)),
                Math.max(Math.max(contrast(g, c00, c11), contrast(g, c01, c10)),
                    Math.max(contrast(g, c01, c11), contrast(g, c10, c11))));
            // Sunflow's threshold doubles per level, so divide the measure by 2^level to compare across levels.
            out[16] = clamp(Math.scalb(contrast, -node.level), 0, 1e6f);
            double maxDiff = 0;
            for (int a = 0; a < 4; a++) {
                for (int b = a + 1; b < 4; b++) {
                    double d = Math.abs(out[1 + 3 * a] - out[1 + 3 * b]) + Math.abs(out[2 + 3 * a] - out[2 + 3 * b])
                        + Math.abs(out[3 + 3 * a] - out[3 + 3 * b]);
                    maxDiff = Math.max(maxDiff, d);
                }
            }
            out[17] = maxDiff;
            out[18] = clamp(g.alpha[c00], 0, 1) + clamp(g.alpha[c01], 0, 1) + clamp(g.alpha[c10], 0, 1)
                + clamp(g.alpha[c11], 0, 1);
        }
        if (schema.featureSet() == FeatureSet.CONTEXT) {
            context.extract(node, out, CONTEXT_START);
        }
        return nonFinite;
    }

    /** Index of the first context feature (after the 13 paper and 6 extended ones). */
    public static final int CONTEXT_START = 19;

    private final ContextFeatures context = new ContextFeatures();

    private static int putColour(SampleGrid g, int i, double[] out, int at) {
        out[at] = g.displayRed[i];
        out[at + 1] = g.displayGreen[i];
        out[at + 2] = g.displayBlue[i];
        return DisplayColour.isFinite(g.red[i], g.green[i], g.blue[i]) ? 0 : 1;
    }

    private static float dot(SampleGrid g, int a, int b) {
        float d = g.normalX[a] * g.normalX[b] + g.normalY[a] * g.normalY[b] + g.normalZ[a] * g.normalZ[b];
        return Float.isNaN(d) ? -3f : d;
    }

    /** Sunflow's per-channel contrast |a-b|/(a+b), largest channel; 0 where undefined. */
    private static float contrast(SampleGrid g, int a, int b) {
        float m = Math.max(ratio(g.red[a], g.red[b]), Math.max(ratio(g.green[a], g.green[b]), ratio(g.blue[a], g.blue[b])));
        return m;
    }

    private static float ratio(float a, float b) {
        float r = Math.abs(a - b) / (a + b);
        return Float.isFinite(r) ? Math.abs(r) : (Float.isNaN(r) ? 0f : 1e6f);
    }

    private static float clamp(float v, float lo, float hi) {
        if (Float.isNaN(v)) {
            return lo;
        }
        return v < lo ? lo : (v > hi ? hi : v);
    }
}
