package org.lass.image;

import java.awt.image.BufferedImage;
import java.util.Arrays;
import org.lass.grid.DisplayColour;

/**
 * A width x height float RGB image with optional alpha, stored row by row in flat arrays.
 *
 * <p>A buffer is either <em>linear</em> (radiance as Sunflow hands it to a {@code Display}; read
 * through {@link DisplayColour#encode}) or <em>display-referred</em> (values already encoded, e.g.
 * 8-bit PNG values / 255; read through a plain clamp to [0, 1]). Either way {@link #displayRgb}
 * gives the display-referred value the metrics compare: clamped to [0, 1], with NaN mapped to 0,
 * +infinity to 1 and -infinity to 0.
 *
 * <p>Writes to distinct pixels from several threads are safe as long as the readers start after
 * the writers have finished (for example after the render returns).
 */
public final class ImageBuffer {
    private final int width;
    private final int height;
    private final boolean linear;
    /** r, g, b of pixel (x, y) at {@code 3 * (y * width + x)}. */
    private final float[] rgb;
    /** Alpha per pixel, or null when the image has no alpha channel. */
    private final float[] alpha;

    private ImageBuffer(int width, int height, boolean linear, boolean withAlpha) {
        if (width <= 0 || height <= 0) {
            throw new IllegalArgumentException(
                    "image size must be positive, got " + width + "x" + height);
        }
        if ((long) width * height * 3 > Integer.MAX_VALUE) {
            throw new IllegalArgumentException("image too large: " + width + "x" + height);
        }
        this.width = width;
        this.height = height;
        this.linear = linear;
        this.rgb = new float[width * height * 3];
        this.alpha = withAlpha ? new float[width * height] : null;
        if (alpha != null) {
            Arrays.fill(alpha, 1f);
        }
    }

    /** A black linear-radiance image with an alpha channel (initially 1 everywhere). */
    public static ImageBuffer linear(int width, int height) {
        return new ImageBuffer(width, height, true, true);
    }

    /** A black display-referred image without alpha. */
    public static ImageBuffer displayReferred(int width, int height) {
        return new ImageBuffer(width, height, false, false);
    }

    /**
     * A display-referred copy of an 8-bit image: each channel is its value / 255; alpha is kept
     * when the image has one.
     */
    public static ImageBuffer fromDisplayImage(BufferedImage image) {
        boolean withAlpha = image.getColorModel().hasAlpha();
        ImageBuffer buffer = new ImageBuffer(image.getWidth(), image.getHeight(), false, withAlpha);
        int w = buffer.width;
        int[] row = new int[w];
        for (int y = 0; y < buffer.height; y++) {
            image.getRGB(0, y, w, 1, row, 0, w);
            for (int x = 0; x < w; x++) {
                int argb = row[x];
                int i = 3 * (y * w + x);
                buffer.rgb[i] = ((argb >> 16) & 0xff) / 255f;
                buffer.rgb[i + 1] = ((argb >> 8) & 0xff) / 255f;
                buffer.rgb[i + 2] = (argb & 0xff) / 255f;
                if (withAlpha) {
                    buffer.alpha[y * w + x] = ((argb >>> 24) & 0xff) / 255f;
                }
            }
        }
        return buffer;
    }

    public int width() {
        return width;
    }

    public int height() {
        return height;
    }

    public int pixelCount() {
        return width * height;
    }

    /** True for linear radiance, false for display-referred values. */
    public boolean isLinear() {
        return linear;
    }

    public boolean hasAlpha() {
        return alpha != null;
    }

    /** Sets the stored (linear or display-referred, as this buffer is) RGB of one pixel. */
    public void setRgb(int x, int y, float r, float g, float b) {
        int i = 3 * index(x, y);
        rgb[i] = r;
        rgb[i + 1] = g;
        rgb[i + 2] = b;
    }

    /** Sets the alpha of one pixel; fails if this buffer has no alpha channel. */
    public void setAlpha(int x, int y, float a) {
        if (alpha == null) {
            throw new IllegalStateException("this image has no alpha channel");
        }
        alpha[index(x, y)] = a;
    }

    /** The stored value of channel 0 (red), 1 (green) or 2 (blue), as set. */
    public float rgb(int x, int y, int channel) {
        return rgb[3 * index(x, y) + checkChannel(channel)];
    }

    /** The alpha of one pixel, 1 when this buffer has no alpha channel. */
    public float alpha(int x, int y) {
        int i = index(x, y);
        return alpha == null ? 1f : alpha[i];
    }

    /** The display-referred value of one channel, in [0, 1] and finite. */
    public float displayRgb(int x, int y, int channel) {
        return toDisplay(rgb[3 * index(x, y) + checkChannel(channel)]);
    }

    /**
     * All display-referred values, r, g, b per pixel row by row (a new array, so metrics over
     * large images encode each value once).
     */
    public float[] displayPixels() {
        float[] out = new float[rgb.length];
        for (int i = 0; i < rgb.length; i++) {
            out[i] = toDisplay(rgb[i]);
        }
        return out;
    }

    /** Whether all three stored channels of a pixel are finite. */
    public boolean isFinite(int x, int y) {
        int i = 3 * index(x, y);
        return DisplayColour.isFinite(rgb[i], rgb[i + 1], rgb[i + 2]);
    }

    /** The number of pixels with at least one non-finite (NaN or infinite) RGB channel. */
    public long nonFinitePixelCount() {
        long count = 0;
        for (int i = 0; i < rgb.length; i += 3) {
            if (!DisplayColour.isFinite(rgb[i], rgb[i + 1], rgb[i + 2])) {
                count++;
            }
        }
        return count;
    }

    /**
     * An 8-bit image of the display-referred values, rounded as Sunflow rounds
     * ({@code (int) (v * 255 + 0.5)}); ARGB when this buffer has alpha, else RGB. Colours are
     * written as they are, not divided by alpha.
     */
    public BufferedImage toDisplayImage() {
        BufferedImage image = new BufferedImage(width, height,
                alpha != null ? BufferedImage.TYPE_INT_ARGB : BufferedImage.TYPE_INT_RGB);
        int[] row = new int[width];
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                int p = y * width + x;
                int i = 3 * p;
                int a = alpha != null ? DisplayColour.to8Bit(clampUnit(alpha[p])) : 255;
                row[x] = (a << 24)
                        | (DisplayColour.to8Bit(toDisplay(rgb[i])) << 16)
                        | (DisplayColour.to8Bit(toDisplay(rgb[i + 1])) << 8)
                        | DisplayColour.to8Bit(toDisplay(rgb[i + 2]));
            }
            image.setRGB(0, y, width, 1, row, 0, width);
        }
        return image;
    }

    @Override
    public String toString() {
        return "ImageBuffer(" + width + "x" + height + ", " + (linear ? "linear" : "display-referred")
                + (alpha != null ? ", alpha" : "") + ")";
    }

    private float toDisplay(float value) {
        return linear ? DisplayColour.encode(value) : clampUnit(value);
    }

    /** Clamp to [0, 1] with the same non-finite mapping as {@link DisplayColour#encode}. */
    private static float clampUnit(float v) {
        if (Float.isNaN(v) || v <= 0f) {
            return 0f;
        }
        return v >= 1f ? 1f : v;
    }

    private int index(int x, int y) {
        if (x < 0 || x >= width || y < 0 || y >= height) {
            throw new IndexOutOfBoundsException(
                    "pixel (" + x + ", " + y + ") outside " + width + "x" + height + " image");
        }
        return y * width + x;
    }

    private static int checkChannel(int channel) {
        if (channel < 0 || channel > 2) {
            throw new IndexOutOfBoundsException("channel must be 0, 1 or 2, got " + channel);
        }
        return channel;
    }
}
