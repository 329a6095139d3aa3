package org.lass.render;

/**
 * The pixels per image pixel of the samples-per-pixel heatmap ({@code --heatmap}): the one rule that
 * both the heatmap written after a render and the memory budget checked before it read.
 */
final class HeatmapScale {
    /** The width the heatmap is scaled up towards. */
    static final int TARGET_WIDTH = 640;
    /** The most pixels one image pixel takes across. */
    static final int MAX_SCALE = 8;

    private HeatmapScale() {
    }

    /** 1 to {@link #MAX_SCALE}: as many as keep an image {@code width} pixels wide within {@link #TARGET_WIDTH}. */
    static int forWidth(int width) {
        return Math.max(1, Math.min(MAX_SCALE, TARGET_WIDTH / Math.max(1, width)));
    }
}
