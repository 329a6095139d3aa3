package org.lass.gui;

import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.lass.grid.DisplayColour;
import org.lass.image.ImageBuffer;
import org.sunflow.image.Color;

/**
 * The pixels of one render as they arrive: the linear image, its 8-bit display copy, which
 * pixels have a colour, the buckets in progress, bucket progress and the per-pixel sample counts
 * with how they read as levels. Not thread-safe: {@link PreviewModel} and its readers call it
 * under the model's lock.
 */
final class FrameBuffer {
    private int width;
    private int height;
    private int bucketSize;
    private int totalBuckets;
    private int bucketsDone;
    private ImageBuffer linear;
    private BufferedImage displayImage;
    private boolean[] rendered;
    private int renderedCount;
    private final Map<Integer, int[]> bucketsInProgress = new LinkedHashMap<>();
    private int[] samplesPerPixel;
    private SampleLevels levels;

    void begin(int w, int h, int size) {
        if (w <= 0 || h <= 0) {
            throw new IllegalArgumentException("image size must be positive, got " + w + "x" + h);
        }
        width = w;
        height = h;
        bucketSize = Math.max(1, size);
        totalBuckets = ceilDiv(w, bucketSize) * ceilDiv(h, bucketSize);
        bucketsDone = 0;
        linear = ImageBuffer.linear(w, h);
        displayImage = new BufferedImage(w, h, BufferedImage.TYPE_INT_RGB);
        rendered = new boolean[w * h];
        renderedCount = 0;
        bucketsInProgress.clear();
        samplesPerPixel = null;
    }

    void prepare(int x, int y, int w, int h, int id) {
        bucketsInProgress.put(id, new int[] {x, y, w, h});
    }

    void update(int x, int y, int w, int h, Color[] data, float[] alpha) {
        checkInside(x, y, w, h);
        int[] row = new int[w];
        for (int j = 0; j < h; j++) {
            for (int i = 0; i < w; i++) {
                int source = i + j * w;
                float[] rgb = data[source].getRGB();
                setPixel(x + i, y + j, rgb[0], rgb[1], rgb[2], alpha == null ? 1f : alpha[source]);
                row[i] = displayRgb(rgb[0], rgb[1], rgb[2]);
            }
            displayImage.setRGB(x, y + j, w, 1, row, 0, w);
        }
        // Sunflow keys prepare by thread: forget the bucket that covers this area.
        bucketsInProgress.values().removeIf(b -> b[0] == x && b[1] == y && b[2] == w && b[3] == h);
        bucketsDone = Math.min(totalBuckets, bucketsDone + 1);
    }

    void fill(int x, int y, int w, int h, Color c, float alpha) {
        checkInside(x, y, w, h);
        float[] rgb = c.getRGB();
        int colour = displayRgb(rgb[0], rgb[1], rgb[2]);
        for (int j = 0; j < h; j++) {
            for (int i = 0; i < w; i++) {
                setPixel(x + i, y + j, rgb[0], rgb[1], rgb[2], alpha);
                displayImage.setRGB(x + i, y + j, colour);
            }
        }
    }

    void clearBucketsInProgress() {
        bucketsInProgress.clear();
    }

    void setSamples(int[] samples, SampleLevels sampleLevels) {
        samplesPerPixel = samples;
        levels = sampleLevels;
    }

    private void setPixel(int x, int y, float r, float g, float b, float a) {
        linear.setRgb(x, y, r, g, b);
        linear.setAlpha(x, y, a);
        int p = x + y * width;
        if (!rendered[p]) {
            rendered[p] = true;
            renderedCount++;
        }
    }

    private void checkInside(int x, int y, int w, int h) {
        if (linear == null) {
            throw new IllegalStateException("imageUpdate before imageBegin");
        }
        if (x < 0 || y < 0 || w < 0 || h < 0 || x + w > width || y + h > height) {
            throw new IndexOutOfBoundsException("bucket " + w + "x" + h + " at (" + x + ", " + y
                    + ") lies outside the " + width + "x" + height + " image");
        }
    }

    /** Packed 8-bit RGB of a linear colour, encoded and rounded as {@link ImageBuffer#toDisplayImage}. */
    static int displayRgb(float r, float g, float b) {
        return (DisplayColour.to8Bit(DisplayColour.encode(r)) << 16)
                | (DisplayColour.to8Bit(DisplayColour.encode(g)) << 8)
                | DisplayColour.to8Bit(DisplayColour.encode(b));
    }

    boolean hasImage() {
        return linear != null;
    }

    int width() {
        return width;
    }

    int height() {
        return height;
    }

    int bucketsDone() {
        return bucketsDone;
    }

    int totalBuckets() {
        return totalBuckets;
    }

    int renderedPixels() {
        return renderedCount;
    }

    /** Every bucket arrived and every pixel has a colour. */
    boolean complete() {
        return linear != null && bucketsDone >= totalBuckets && renderedCount == width * height;
    }

    /** Every pixel has a colour (a progressive render fills pixels, not buckets). */
    boolean allPixels() {
        return linear != null && renderedCount == width * height;
    }

    boolean isRendered(int p) {
        return rendered[p];
    }

    List<int[]> bucketsInProgress() {
        List<int[]> copy = new ArrayList<>();
        for (int[] b : bucketsInProgress.values()) {
            copy.add(b.clone());
        }
        return copy;
    }

    /** The live per-pixel counts (may be null), shared with the sampler: read only. */
    int[] samples() {
        return samplesPerPixel;
    }

    SampleLevels levels() {
        return levels;
    }

    /** Mean of the per-pixel counts over the rendered pixels; NaN when unknown. */
    double meanSamples() {
        if (samplesPerPixel == null || renderedCount == 0) {
            return Double.NaN;
        }
        long sum = 0;
        for (int p = 0; p < rendered.length; p++) {
            if (rendered[p]) {
                sum += samplesPerPixel[p];
            }
        }
        return (double) sum / renderedCount;
    }

    ImageBuffer linear() {
        return linear;
    }

    BufferedImage display() {
        return displayImage;
    }

    private static int ceilDiv(int a, int b) {
        return (a + b - 1) / b;
    }
}
