package org.lass.sampling;

/**
 * One learning patch: a small square of pixels inside one bucket, its geometry (pixels, grid,
 * window) and where its grid sits in its bucket's. The learning lays patches out ({@code
 * learning.LearnPatches}); the sampler traces them at full depth ({@link BucketPhases#tracePatches})
 * and the bucket they lie in takes their samples ({@link PatchSamples}).
 *
 * @param originX the patch grid's point (0, 0) in absolute subpixel coordinates
 * @param offsetX the patch grid's point (0, 0) in its bucket's grid
 */
public record Patch(int bucketX, int bucketY, BucketGeometry geometry, int originX, int originY, int offsetX,
                    int offsetY) {
    public long pixels() {
        return (long) geometry.width() * geometry.height();
    }

    /** Pixels from pixel (x, y) to the patch, along the farther axis: 0 inside it. */
    public int distance(int x, int y) {
        int dx = Math.max(Math.max(geometry.x0() - x, x - (geometry.x0() + geometry.width() - 1)), 0);
        int dy = Math.max(Math.max(geometry.y0() - y, y - (geometry.y0() + geometry.height() - 1)), 0);
        return Math.max(dx, dy);
    }
}
