package org.lass.sampling;

/**
 * Where a bucket lies: its pixels (x0, y0, width, height) and its grid of subpixel corners, whose
 * point (0, 0) sits {@code border} subpixels above and left of the bucket's first pixel.
 */
public record BucketGeometry(int x0, int y0, int width, int height, int gridWidth, int gridHeight,
                             int border, SamplerSettings settings) {
    /** Grid x of the first subpixel column of pixel column {@code px} (relative to the bucket). */
    public int gridXOfPixel(int px) {
        return px * settings.subpixelsPerPixel + border;
    }

    public int gridYOfPixel(int py) {
        return py * settings.subpixelsPerPixel + border;
    }
}
