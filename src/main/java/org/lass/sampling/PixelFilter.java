package org.lass.sampling;

import org.lass.grid.SampleGrid;
import org.sunflow.core.Display;
import org.sunflow.image.Color;

/**
 * Pixels from a bucket's grid, as Sunflow's bucket sampler filters them: each pixel is the
 * filter's weighted mean of the {@code (2f+1)^2} grid points from its own first subpixel corner
 * on, skipping those farther than half the filter's width from its centre; also the primary
 * samples each pixel's subpixels took.
 */
final class PixelFilter {
    private final SamplerSettings settings;

    PixelFilter(SamplerSettings settings) {
        this.settings = settings;
    }

    /** Filters the pixels (x0, y0, bw, bh) of grid {@code g} and shows them on {@code display}. */
    void show(Display display, SampleGrid g, int x0, int y0, int bw, int bh) {
        float[] rgba = pixels(g, x0, y0, bw, bh, settings.filterBorder);
        Color[] rgb = new Color[bw * bh];
        float[] alpha = new float[bw * bh];
        for (int i = 0; i < rgb.length; i++) {
            rgb[i] = new Color(rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2]);
            alpha[i] = rgba[4 * i + 3];
        }
        display.imageUpdate(x0, y0, bw, bh, rgb, alpha);
    }

    /**
     * Channel {@code c} of pixel {@code i} of {@link #pixels}' output as Sunflow's writers store it:
     * colour divided by coverage (alpha), so a pixel partly against empty space shows its objects'
     * colour at full strength. No coverage gives black, or white for light with none (as 0 times
     * infinity and x times infinity do there).
     */
    static float written(float[] rgba, int i, int c) {
        float a = rgba[4 * i + 3];
        float v = rgba[4 * i + c];
        return a > 0f ? v / a : (v > 0f ? Float.POSITIVE_INFINITY : 0f);
    }

    /**
     * The pixels (x0, y0, bw, bh) filtered from grid {@code g}, whose first pixel's first subpixel
     * is grid point (border, border): red, green, blue, alpha per pixel, row by row.
     */
    float[] pixels(SampleGrid g, int x0, int y0, int bw, int bh, int border) {
        SamplerSettings s = settings;
        float[] rgba = new float[4 * bw * bh];
        int fs = s.filterBorder;
        int shift = border - fs;
        float fhs = s.filterHalfSize;
        int sps = s.subpixelsPerPixel;
        float cy = s.imageHeight - (y0 + 0.5f);
        for (int y = 0, index = 0; y < bh; y++, cy--) {
            float cx = x0 + 0.5f;
            for (int x = 0; x < bw; x++, index++, cx++) {
                float r = 0f;
                float gr = 0f;
                float b = 0f;
                float a = 0f;
                float weight = 0f;
                for (int j = -fs, sy = y * sps + shift; j <= fs; j++, sy++) {
                    for (int i = -fs, sx = x * sps + shift, p = sx + sy * g.width; i <= fs; i++, sx++, p++) {
                        float dx = g.rasterX[p] - cx;
                        if (Math.abs(dx) > fhs) {
                            continue;
                        }
                        float dy = g.rasterY[p] - cy;
                        if (Math.abs(dy) > fhs) {
                            continue;
                        }
                        float f = s.filter.get(dx, dy);
                        if (g.hasColour(p)) {
                            r += f * g.red[p];
                            gr += f * g.green[p];
                            b += f * g.blue[p];
                        }
                        a += f * g.alpha[p];
                        weight += f;
                    }
                }
                float invWeight = 1.0f / weight;
                rgba[4 * index] = r * invWeight;
                rgba[4 * index + 1] = gr * invWeight;
                rgba[4 * index + 2] = b * invWeight;
                rgba[4 * index + 3] = a * invWeight;
            }
        }
        return rgba;
    }

    /**
     * Writes into {@code samplesPerPixel} (image-wide, row-major) the primary samples of each
     * pixel (x0, y0, bw, bh): its sampled subpixel corners times the rays per point.
     */
    void countSamples(SampleGrid g, int x0, int y0, int bw, int bh, int border, int[] samplesPerPixel) {
        int sps = settings.subpixelsPerPixel;
        for (int y = 0; y < bh; y++) {
            for (int x = 0; x < bw; x++) {
                int count = 0;
                for (int j = 0; j < sps; j++) {
                    for (int i = 0; i < sps; i++) {
                        if (g.isSampled(g.index(x * sps + border + i, y * sps + border + j))) {
                            count++;
                        }
                    }
                }
                samplesPerPixel[(x0 + x) + (y0 + y) * settings.imageWidth] = count * settings.samplesPerPoint;
            }
        }
    }
}
