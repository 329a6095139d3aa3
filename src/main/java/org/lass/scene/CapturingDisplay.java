package org.lass.scene;

import org.lass.image.ImageBuffer;

import org.sunflow.core.Display;
import org.sunflow.image.Color;

/**
 * A Sunflow {@link Display} that keeps every pixel's float RGB (as Sunflow hands it over: linear
 * radiance after the pixel filter) and alpha, and optionally forwards each call to another
 * display (a file writer, a window).
 */
public final class CapturingDisplay implements Display {
    private final Display forward;
    private int width;
    private int height;
    private float[] rgb = new float[0];
    private float[] alpha = new float[0];
    private boolean ended;

    /** A display that only captures. */
    public CapturingDisplay() {
        this(null);
    }

    /** A display that captures and forwards to {@code forward} (may be null). */
    public CapturingDisplay(Display forward) {
        this.forward = forward;
    }

    @Override
    public synchronized void imageBegin(int w, int h, int bucketSize) {
        width = w;
        height = h;
        rgb = new float[w * h * 3];
        alpha = new float[w * h];
        ended = false;
        if (forward != null) {
            forward.imageBegin(w, h, bucketSize);
        }
    }

    @Override
    public synchronized void imagePrepare(int x, int y, int w, int h, int id) {
        if (forward != null) {
            forward.imagePrepare(x, y, w, h, id);
        }
    }

    @Override
    public synchronized void imageUpdate(int x, int y, int w, int h, Color[] data, float[] alphaData) {
        for (int j = 0; j < h; j++) {
            for (int i = 0; i < w; i++) {
                int source = i + j * w;
                int pixel = (x + i) + (y + j) * width;
                float[] c = data[source].getRGB();
                rgb[3 * pixel] = c[0];
                rgb[3 * pixel + 1] = c[1];
                rgb[3 * pixel + 2] = c[2];
                alpha[pixel] = alphaData[source];
            }
        }
        if (forward != null) {
            forward.imageUpdate(x, y, w, h, data, alphaData);
        }
    }

    @Override
    public synchronized void imageFill(int x, int y, int w, int h, Color c, float a) {
        float[] value = c.getRGB();
        for (int j = 0; j < h; j++) {
            for (int i = 0; i < w; i++) {
                int pixel = (x + i) + (y + j) * width;
                rgb[3 * pixel] = value[0];
                rgb[3 * pixel + 1] = value[1];
                rgb[3 * pixel + 2] = value[2];
                alpha[pixel] = a;
            }
        }
        if (forward != null) {
            forward.imageFill(x, y, w, h, c, a);
        }
    }

    @Override
    public synchronized void imageEnd() {
        ended = true;
        if (forward != null) {
            forward.imageEnd();
        }
    }

    public synchronized int width() {
        return width;
    }

    public synchronized int height() {
        return height;
    }

    /** Whether {@code imageEnd} was called after the last {@code imageBegin}. */
    public synchronized boolean ended() {
        return ended;
    }

    /** The red, green and blue of pixel (x, y); y = 0 is the top row. */
    public synchronized float[] rgb(int x, int y) {
        int pixel = x + y * width;
        return new float[] {rgb[3 * pixel], rgb[3 * pixel + 1], rgb[3 * pixel + 2]};
    }

    /** The alpha (coverage) of pixel (x, y). */
    public synchronized float alpha(int x, int y) {
        return alpha[x + y * width];
    }

    /** A copy of all pixels' RGB, row by row from the top, three floats a pixel. */
    public synchronized float[] rgbPixels() {
        return rgb.clone();
    }

    /** A copy of all pixels' alpha, row by row from the top. */
    public synchronized float[] alphaPixels() {
        return alpha.clone();
    }

    /** The pixels as a linear-radiance image with alpha. */
    public synchronized ImageBuffer toLinearImage() {
        ImageBuffer b = ImageBuffer.linear(width, height);
        for (int y = 0, p = 0; y < height; y++) {
            for (int x = 0; x < width; x++, p++) {
                b.setRgb(x, y, rgb[3 * p], rgb[3 * p + 1], rgb[3 * p + 2]);
                b.setAlpha(x, y, alpha[p]);
            }
        }
        return b;
    }

    /**
     * The pixels' colours as Sunflow's writers store them, before encoding and rounding: linear
     * radiance divided by coverage (alpha), so a pixel partly against empty space has its objects'
     * colour at full strength; no coverage gives black, or white for light with none (infinity).
     * What lass's errors measure (the sampler's written colour); the coverage stays the alpha.
     */
    public synchronized ImageBuffer toWrittenLinearImage() {
        ImageBuffer b = ImageBuffer.linear(width, height);
        for (int y = 0, p = 0; y < height; y++) {
            for (int x = 0; x < width; x++, p++) {
                float a = alpha[p];
                b.setRgb(x, y, written(rgb[3 * p], a), written(rgb[3 * p + 1], a), written(rgb[3 * p + 2], a));
                b.setAlpha(x, y, a);
            }
        }
        return b;
    }

    private static float written(float value, float coverage) {
        return coverage > 0f ? value / coverage : value > 0f ? Float.POSITIVE_INFINITY : 0f;
    }

    /**
     * The pixels as Sunflow's PNG writer stores them (colour divided by alpha, sRGB, 8 bits), for
     * comparing with an 8-bit reference image.
     */
    public synchronized ImageBuffer toWrittenImage() {
        ImageBuffer b = ImageBuffer.displayReferred(width, height);
        for (int y = 0, p = 0; y < height; y++) {
            for (int x = 0; x < width; x++, p++) {
                int argb = new Color(rgb[3 * p], rgb[3 * p + 1], rgb[3 * p + 2]).mul(1.0f / alpha[p]).toNonLinear()
                    .toRGBA(alpha[p]);
                b.setRgb(x, y, ((argb >> 16) & 0xff) / 255f, ((argb >> 8) & 0xff) / 255f, (argb & 0xff) / 255f);
            }
        }
        return b;
    }
}
