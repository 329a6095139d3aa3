package org.lass.gui;

/**
 * How a render's per-pixel sample counts read as refine levels: its aa depths and the rays per
 * grid point.
 */
public record SampleLevels(int minDepth, int maxDepth, int samplesPerPoint) {
    public SampleLevels {
        if (samplesPerPoint < 1) {
            throw new IllegalArgumentException("samples per grid point must be >= 1, got " + samplesPerPoint);
        }
        if (maxDepth < minDepth) {
            throw new IllegalArgumentException("aa max depth " + maxDepth + " is below min depth " + minDepth);
        }
    }

    /**
     * The deepest level a pixel's samples show: with {@code n} grid points in the pixel (its
     * count divided by the rays per point), the smallest {@code L} with {@code 4^L >= n}, capped
     * at the aa max depth; a pixel with no grid point of its own is at the aa min depth (below
     * zero: nodes larger than a pixel). A pixel refined uniformly to level L holds exactly 4^L
     * points; shared edge points from refined neighbours can add a few, which this rounds up.
     */
    public int deepestLevel(int samples) {
        int points = samples / samplesPerPoint;
        if (points <= 0) {
            return Math.min(0, minDepth);
        }
        int level = 0;
        long capacity = 1;
        while (capacity < points) {
            capacity *= 4;
            level++;
        }
        return Math.min(level, Math.max(0, maxDepth));
    }
}
