package org.lass.sampling;

import org.lass.grid.Node;
import org.lass.grid.SampleGrid;
import org.sunflow.image.Color;

/**
 * Sunflow's own rule: refine when any pair of corners differs in instance or shader, has colour
 * contrast above the level's threshold (which doubles per level), differs in alpha by more than
 * the threshold relative to their sum, or has normals whose dot product is below 0.9. A scale
 * other than 1 is the rule at another {@code -contrast} (the render's times the scale), as
 * {@code --quality} calibrates it; the instance, shader and normal tests do not depend on it.
 */
public final class ContrastPolicy implements RefinePolicy {
    private final Color first = new Color();
    private final Color second = new Color();
    private final float scale;

    /** The rule at the render's own contrast threshold. */
    public ContrastPolicy() {
        this(1);
    }

    /** The rule at {@code scale} times the render's contrast threshold. */
    public ContrastPolicy(float scale) {
        if (!(scale > 0) || Float.isInfinite(scale)) {
            throw new IllegalArgumentException("a contrast scale must be a positive number, got " + scale);
        }
        this.scale = scale;
    }

    /** Sunflow's rule at {@code scale} times the render's contrast threshold. */
    public static PolicyFactory scaled(double scale) {
        float f = (float) scale;
        return s -> new ContrastPolicy(f);
    }

    @Override
    public String name() {
        return scale == 1 ? "contrast" : "contrast x" + scale;
    }

    @Override
    public boolean refine(Node node) {
        SampleGrid g = node.grid;
        int c00 = node.corner00();
        int c01 = node.corner01();
        int c10 = node.corner10();
        int c11 = node.corner11();
        float t = scale == 1 ? node.contrastThreshold : node.contrastThreshold * scale;
        // Same pair order as Sunflow, so short-circuiting sees the same values.
        return differs(g, c00, c01, t) || differs(g, c00, c10, t) || differs(g, c00, c11, t)
            || differs(g, c01, c11, t) || differs(g, c10, c11, t) || differs(g, c01, c10, t);
    }

    private boolean differs(SampleGrid g, int a, int b, float threshold) {
        if (g.instance[a] != g.instance[b] || g.shader[a] != g.shader[b]) {
            return true;
        }
        first.set(g.red[a], g.green[a], g.blue[a]);
        second.set(g.red[b], g.green[b], g.blue[b]);
        if (Color.hasContrast(first, second, threshold)) {
            return true;
        }
        if (Math.abs(g.alpha[a] - g.alpha[b]) / (g.alpha[a] + g.alpha[b]) > threshold) {
            return true;
        }
        float dot = g.normalX[a] * g.normalX[b] + g.normalY[a] * g.normalY[b] + g.normalZ[a] * g.normalZ[b];
        return dot < 0.9f;
    }
}
