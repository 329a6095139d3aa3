package org.lass.sampling;

/**
 * Where a bucket lies: its pixels (x0, y0, width, height) and its grid of subpixel corners, whose
 * point (0, 0) sits {@code border} subpixels above and left of the bucket's first pixel.
 *
 * <p>The node window is the part of the grid whose nodes are decided and whose every point is
 * known: nodes whose top-left corner (x, y) has {@code windowX0 <= x < windowX1} and
 * {@code windowY0 <= y < windowY1}, so their corners run up to {@code windowX1, windowY1}. A
 * rendered bucket's window is its whole grid; a learning patch ({@code learning.LearnPatches}) keeps a
 * margin of coarse samples around its window, so the context features of its nodes are those the
 * bucket they lie in would compute.
 */
public record BucketGeometry(int x0, int y0, int width, int height, int gridWidth, int gridHeight,
                             int border, SamplerSettings settings, int windowX0, int windowY0, int windowX1,
                             int windowY1) {
    /** A bucket whose window is its whole grid. */
    public BucketGeometry(int x0, int y0, int width, int height, int gridWidth, int gridHeight, int border,
                          SamplerSettings settings) {
        this(x0, y0, width, height, gridWidth, gridHeight, border, settings, 0, 0, gridWidth - 1, gridHeight - 1);
    }

    /** Grid x of the first subpixel column of pixel column {@code px} (relative to the bucket). */
    public int gridXOfPixel(int px) {
        return px * settings.subpixelsPerPixel + border;
    }

    public int gridYOfPixel(int py) {
        return py * settings.subpixelsPerPixel + border;
    }

    /** Index of the first point of the window (corners included) that was not traced, or -1. */
    public int firstUnsampledInWindow(org.lass.grid.SampleGrid grid) {
        int x1 = Math.min(windowX1, grid.width - 1);
        int y1 = Math.min(windowY1, grid.height - 1);
        for (int y = windowY0; y <= y1; y++) {
            for (int x = windowX0; x <= x1; x++) {
                int i = grid.index(x, y);
                if (!grid.isSampled(i)) {
                    return i;
                }
            }
        }
        return -1;
    }
}
