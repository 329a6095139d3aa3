package org.lass.metrics;

import org.lass.image.ImageBuffer;
import org.lass.image.ImageIo;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;

/**
 * A per-pixel grid of numbers (primary samples per pixel, refine decisions, per-pixel error)
 * drawn as a colour-mapped image with a legend strip below it: what is shown, a colour bar, and
 * tick labels at the range ends and a few round values between.
 *
 * <p>Heatmaps are immutable; the {@code with...} methods return changed copies. The range is
 * either taken from the finite data (the default) or fixed, so that several methods can be
 * compared on one scale; values outside a fixed range take the end colours. Non-finite values
 * are drawn grey and ignored by the automatic range. Rendering only draws into a
 * {@link BufferedImage}, so it works headless.
 *
 * <p>This class holds the data and lays out the image; the mapping of values to colours and labels
 * is {@link ColourScale} (on {@link ColourRamp}), the legend strip {@link HeatmapLegend}.
 */
public final class Heatmap {
    /** Height in pixels of the legend strip under the data. */
    public static final int LEGEND_HEIGHT = HeatmapLegend.HEIGHT;
    /** The image is at least this wide so that the legend stays readable for small renders. */
    public static final int MIN_LEGEND_WIDTH = 320;
    /** Colour of non-finite values: a grey that the ramp never produces. */
    public static final int NON_FINITE_RGB = ColourScale.NON_FINITE_RGB;

    private final float[] values;
    private final int width;
    private final int height;
    private final String quantity;
    private final ColourScale colours;
    private final int pixelsPerValue;

    private Heatmap(float[] values, int width, int height, String quantity, ColourScale colours,
            int pixelsPerValue) {
        this.values = values;
        this.width = width;
        this.height = height;
        this.quantity = quantity;
        this.colours = colours;
        this.pixelsPerValue = pixelsPerValue;
    }

    /**
     * A continuous heatmap of {@code width * height} values stored row by row, with automatic
     * range.
     *
     * @param quantity what the values are, shown in the legend (e.g. "summed |RGB error|")
     * @throws IllegalArgumentException when the array length does not match the size
     */
    public static Heatmap of(float[] values, int width, int height, String quantity) {
        checkSize(values.length, width, height);
        float[] copy = values.clone();
        return new Heatmap(copy, width, height, checkQuantity(quantity), ColourScale.ofData(copy, false), 1);
    }

    /**
     * A discrete heatmap of integer values (e.g. primary samples per pixel): ticks are labelled
     * at integers and each integer has one colour. Automatic range.
     *
     * @throws IllegalArgumentException when the array length does not match the size
     */
    public static Heatmap of(int[] values, int width, int height, String quantity) {
        checkSize(values.length, width, height);
        float[] asFloats = new float[values.length];
        for (int i = 0; i < values.length; i++) {
            asFloats[i] = values[i];
        }
        return new Heatmap(asFloats, width, height, checkQuantity(quantity), ColourScale.ofData(asFloats, true), 1);
    }

    /** A heatmap of the per-pixel summed absolute display-referred RGB error of a render. */
    public static Heatmap ofPixelErrors(ImageBuffer test, ImageBuffer reference) {
        return of(ErrorMetrics.perPixelError(test, reference), test.width(), test.height(),
                "summed |RGB error| / pixel");
    }

    /**
     * This heatmap on the fixed range [min, max], for comparing several maps on one scale.
     *
     * @throws IllegalArgumentException unless min and max are finite and min &lt; max
     */
    public Heatmap withRange(double min, double max) {
        if (!Double.isFinite(min) || !Double.isFinite(max) || !(min < max)) {
            throw new IllegalArgumentException(
                    "heatmap range must be finite with min < max, got [" + min + ", " + max + "]");
        }
        return withColours(new ColourScale(min, max, colours.discrete(), true));
    }

    /** This heatmap with its range taken from the finite data (smallest to largest value). */
    public Heatmap withAutoRange() {
        return withColours(ColourScale.ofData(values, colours.discrete()));
    }

    /** This heatmap with values treated as integers (true) or continuous (false). */
    public Heatmap withDiscrete(boolean discreteValues) {
        return withColours(colours.withDiscrete(discreteValues));
    }

    /**
     * This heatmap with each value drawn as a {@code pixelsPerValue}-pixel square, to enlarge
     * small renders.
     *
     * @throws IllegalArgumentException unless 1 &lt;= pixelsPerValue &lt;= 64
     */
    public Heatmap withScale(int pixelsPerValue) {
        if (pixelsPerValue < 1 || pixelsPerValue > 64) {
            throw new IllegalArgumentException(
                    "heatmap scale must be in 1..64, got " + pixelsPerValue);
        }
        return new Heatmap(values, width, height, quantity, colours, pixelsPerValue);
    }

    private Heatmap withColours(ColourScale changed) {
        return new Heatmap(values, width, height, quantity, changed, pixelsPerValue);
    }

    /** The low end of the legend range. */
    public double rangeMin() {
        return colours.min();
    }

    /** The high end of the legend range. */
    public double rangeMax() {
        return colours.max();
    }

    public boolean isFixedRange() {
        return colours.fixed();
    }

    public boolean isDiscrete() {
        return colours.discrete();
    }

    /** Width of the rendered image: the scaled data, widened to {@link #MIN_LEGEND_WIDTH}. */
    public int imageWidth() {
        return Math.max(width * pixelsPerValue, MIN_LEGEND_WIDTH);
    }

    /** Height of the rendered image: the scaled data plus {@link #LEGEND_HEIGHT}. */
    public int imageHeight() {
        return height * pixelsPerValue + LEGEND_HEIGHT;
    }

    /**
     * The values the legend labels, in increasing order: the range ends and round values
     * between them (integers when discrete). One value when the range is a single value.
     */
    public List<Double> tickValues() {
        return colours.tickValues();
    }

    /** The legend text for a tick value. */
    public String tickLabel(double value) {
        return colours.tickLabel(value);
    }

    /** The packed RGB colour a data value is drawn in. */
    public int colourOf(double value) {
        return colours.colourOf(value);
    }

    /**
     * The packed RGB colour of the ramp at {@code t}, clamped to [0, 1]: 0 is the colour of the
     * range minimum, 1 of the maximum.
     */
    public static int rampRgb(double t) {
        return ColourRamp.rgb(t);
    }

    /** Draws the data and the legend. */
    public BufferedImage render() {
        int imageWidth = imageWidth();
        int imageHeight = imageHeight();
        BufferedImage image = new BufferedImage(imageWidth, imageHeight, BufferedImage.TYPE_INT_RGB);
        int[] row = new int[imageWidth];
        for (int y = 0; y < height; y++) {
            Arrays.fill(row, HeatmapLegend.BACKGROUND_RGB);
            for (int x = 0; x < width; x++) {
                int colour = colourOf(values[y * width + x]);
                Arrays.fill(row, x * pixelsPerValue, (x + 1) * pixelsPerValue, colour);
            }
            for (int dy = 0; dy < pixelsPerValue; dy++) {
                image.setRGB(0, y * pixelsPerValue + dy, imageWidth, 1, row, 0, imageWidth);
            }
        }
        HeatmapLegend.draw(image, height * pixelsPerValue, colours, title());
        return image;
    }

    /** Renders and writes the image as a PNG, atomically (see {@link ImageIo#writePng}). */
    public void writePng(Path target) throws IOException {
        ImageIo.writePng(render(), target);
    }

    /** Left end of the colour bar, in image pixels. */
    int barLeft() {
        return HeatmapLegend.barLeft();
    }

    /** Right end (inclusive) of the colour bar, in image pixels. */
    int barRight() {
        return HeatmapLegend.barRight(imageWidth());
    }

    /** A row through the middle of the colour bar, in image pixels. */
    int barMiddleRow() {
        return HeatmapLegend.barMiddleRow(height * pixelsPerValue);
    }

    /** The legend title: the quantity, how the range was chosen, and grey if used. */
    String title() {
        StringBuilder title = new StringBuilder(quantity);
        title.append(colours.fixed() ? "  (fixed scale)" : "  (data range)");
        for (float v : values) {
            if (!Float.isFinite(v)) {
                title.append(", grey: non-finite");
                break;
            }
        }
        return title.toString();
    }

    private static void checkSize(int length, int width, int height) {
        if (width <= 0 || height <= 0) {
            throw new IllegalArgumentException(
                    "heatmap size must be positive, got " + width + "x" + height);
        }
        if ((long) width * height != length) {
            throw new IllegalArgumentException("heatmap of " + width + "x" + height + " needs "
                    + (long) width * height + " values, got " + length);
        }
    }

    private static String checkQuantity(String quantity) {
        if (quantity == null || quantity.isBlank()) {
            throw new IllegalArgumentException("heatmap needs a name for what it shows");
        }
        return quantity;
    }
}
