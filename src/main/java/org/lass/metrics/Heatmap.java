package org.lass.metrics;

import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import java.util.Locale;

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
 */
public final class Heatmap {
    /** Height in pixels of the legend strip under the data. */
    public static final int LEGEND_HEIGHT = 56;
    /** The image is at least this wide so that the legend stays readable for small renders. */
    public static final int MIN_LEGEND_WIDTH = 320;
    /** Colour of non-finite values: a grey that the ramp never produces. */
    public static final int NON_FINITE_RGB = 0x808080;

    private static final int FONT_SIZE = 12;
    private static final int BAR_MARGIN = 8;
    private static final int TITLE_TOP = 3;
    private static final int BAR_TOP = 20;
    private static final int BAR_HEIGHT = 12;
    private static final int TICK_LENGTH = 4;
    private static final int LABEL_TOP = BAR_TOP + BAR_HEIGHT + TICK_LENGTH + 1;
    private static final int LABEL_GAP = 6;
    private static final int BACKGROUND_RGB = 0xffffff;
    private static final int TEXT_RGB = 0x202020;

    /**
     * Control points (position, r, g, b) of the colour ramp: dark purple through red and orange
     * to pale yellow, chosen by hand so that luminance rises steadily along the ramp (so it reads
     * correctly in grey too). Colours in between are interpolated linearly.
     */
    private static final double[][] RAMP = {
        {0.00, 0.00, 0.00, 0.02},
        {0.20, 0.20, 0.04, 0.38},
        {0.40, 0.50, 0.12, 0.42},
        {0.60, 0.80, 0.26, 0.26},
        {0.80, 0.97, 0.56, 0.06},
        {1.00, 0.98, 0.98, 0.62},
    };

    private final float[] values;
    private final int width;
    private final int height;
    private final String quantity;
    private final boolean discrete;
    private final boolean fixedRange;
    private final double rangeMin;
    private final double rangeMax;
    private final int scale;

    private Heatmap(float[] values, int width, int height, String quantity, boolean discrete,
            boolean fixedRange, double rangeMin, double rangeMax, int scale) {
        this.values = values;
        this.width = width;
        this.height = height;
        this.quantity = quantity;
        this.discrete = discrete;
        this.fixedRange = fixedRange;
        this.rangeMin = rangeMin;
        this.rangeMax = rangeMax;
        this.scale = scale;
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
        double[] range = finiteRange(copy);
        return new Heatmap(copy, width, height, checkQuantity(quantity), false, false,
                range[0], range[1], 1);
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
        double[] range = finiteRange(asFloats);
        return new Heatmap(asFloats, width, height, checkQuantity(quantity), true, false,
                range[0], range[1], 1);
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
        return new Heatmap(values, width, height, quantity, discrete, true, min, max, scale);
    }

    /** This heatmap with its range taken from the finite data (smallest to largest value). */
    public Heatmap withAutoRange() {
        double[] range = finiteRange(values);
        return new Heatmap(values, width, height, quantity, discrete, false, range[0], range[1],
                scale);
    }

    /** This heatmap with values treated as integers (true) or continuous (false). */
    public Heatmap withDiscrete(boolean discreteValues) {
        return new Heatmap(values, width, height, quantity, discreteValues, fixedRange, rangeMin,
                rangeMax, scale);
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
        return new Heatmap(values, width, height, quantity, discrete, fixedRange, rangeMin,
                rangeMax, pixelsPerValue);
    }

    /** The low end of the legend range. */
    public double rangeMin() {
        return rangeMin;
    }

    /** The high end of the legend range. */
    public double rangeMax() {
        return rangeMax;
    }

    public boolean isFixedRange() {
        return fixedRange;
    }

    public boolean isDiscrete() {
        return discrete;
    }

    /** Width of the rendered image: the scaled data, widened to {@link #MIN_LEGEND_WIDTH}. */
    public int imageWidth() {
        return Math.max(width * scale, MIN_LEGEND_WIDTH);
    }

    /** Height of the rendered image: the scaled data plus {@link #LEGEND_HEIGHT}. */
    public int imageHeight() {
        return height * scale + LEGEND_HEIGHT;
    }

    /**
     * The values the legend labels, in increasing order: the range ends and round values
     * between them (integers when discrete). One value when the range is a single value.
     */
    public List<Double> tickValues() {
        List<Double> ticks = new ArrayList<>();
        ticks.add(rangeMin);
        if (rangeMax > rangeMin) {
            double step = tickStep();
            long first = (long) Math.floor(rangeMin / step) + 1;
            // At most a dozen candidates: the step gives about four gaps.
            for (long i = first; i * step < rangeMax && i - first < 12; i++) {
                double v = i * step;
                // Skip round values that would sit almost on an end.
                if (v - rangeMin > step * 0.25 && rangeMax - v > step * 0.25) {
                    ticks.add(v);
                }
            }
            ticks.add(rangeMax);
        }
        return Collections.unmodifiableList(ticks);
    }

    /** The legend text for a tick value. */
    public String tickLabel(double value) {
        if (discrete && value == Math.rint(value)) {
            return Long.toString((long) value);
        }
        int decimals = rangeMax > rangeMin
                ? Math.max(0, -(int) Math.floor(Math.log10(tickStep()) + 1e-9)) : 2;
        if (value == rangeMin || value == rangeMax) {
            decimals++; // range ends are arbitrary numbers, show one more digit
        }
        return String.format(Locale.ROOT, "%." + Math.min(decimals, 8) + "f", value);
    }

    /** The packed RGB colour a data value is drawn in. */
    public int colourOf(double value) {
        if (!Double.isFinite(value)) {
            return NON_FINITE_RGB;
        }
        double v = discrete ? Math.rint(value) : value;
        double t;
        if (v >= rangeMax) {
            t = 1;
        } else if (v <= rangeMin) {
            t = 0;
        } else {
            t = (v - rangeMin) / (rangeMax - rangeMin);
        }
        return rampRgb(t);
    }

    /**
     * The packed RGB colour of the ramp at {@code t}, clamped to [0, 1]: 0 is the colour of the
     * range minimum, 1 of the maximum.
     */
    public static int rampRgb(double t) {
        double u = Double.isNaN(t) ? 0 : Math.max(0, Math.min(1, t));
        int segment = 1;
        while (segment < RAMP.length - 1 && u > RAMP[segment][0]) {
            segment++;
        }
        double[] lo = RAMP[segment - 1];
        double[] hi = RAMP[segment];
        double f = (u - lo[0]) / (hi[0] - lo[0]);
        int r = channel(lo[1] + f * (hi[1] - lo[1]));
        int g = channel(lo[2] + f * (hi[2] - lo[2]));
        int b = channel(lo[3] + f * (hi[3] - lo[3]));
        return (r << 16) | (g << 8) | b;
    }

    /** Draws the data and the legend. */
    public BufferedImage render() {
        int imageWidth = imageWidth();
        int imageHeight = imageHeight();
        BufferedImage image = new BufferedImage(imageWidth, imageHeight, BufferedImage.TYPE_INT_RGB);
        int[] row = new int[imageWidth];
        for (int y = 0; y < height; y++) {
            Arrays.fill(row, BACKGROUND_RGB);
            for (int x = 0; x < width; x++) {
                int colour = colourOf(values[y * width + x]);
                Arrays.fill(row, x * scale, (x + 1) * scale, colour);
            }
            for (int dy = 0; dy < scale; dy++) {
                image.setRGB(0, y * scale + dy, imageWidth, 1, row, 0, imageWidth);
            }
        }
        drawLegend(image, height * scale);
        return image;
    }

    /** Renders and writes the image as a PNG, atomically (see {@link ImageIo#writePng}). */
    public void writePng(Path target) throws IOException {
        ImageIo.writePng(render(), target);
    }

    /** Left end of the colour bar, in image pixels. */
    int barLeft() {
        return BAR_MARGIN;
    }

    /** Right end (inclusive) of the colour bar, in image pixels. */
    int barRight() {
        return imageWidth() - BAR_MARGIN - 1;
    }

    /** A row through the middle of the colour bar, in image pixels. */
    int barMiddleRow() {
        return height * scale + BAR_TOP + BAR_HEIGHT / 2;
    }

    /** The legend title: the quantity, how the range was chosen, and grey if used. */
    String title() {
        StringBuilder title = new StringBuilder(quantity);
        title.append(fixedRange ? "  (fixed scale)" : "  (data range)");
        for (float v : values) {
            if (!Float.isFinite(v)) {
                title.append(", grey: non-finite");
                break;
            }
        }
        return title.toString();
    }

    private void drawLegend(BufferedImage image, int top) {
        Graphics2D g = image.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING,
                    RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setColor(new Color(BACKGROUND_RGB));
            g.fillRect(0, top, image.getWidth(), LEGEND_HEIGHT);
            g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, FONT_SIZE));
            FontMetrics metrics = g.getFontMetrics();
            g.setColor(new Color(TEXT_RGB));
            g.drawString(title(), BAR_MARGIN, top + TITLE_TOP + metrics.getAscent());

            int left = barLeft();
            int right = barRight();
            for (int x = left; x <= right; x++) {
                double v = right > left
                        ? rangeMin + (rangeMax - rangeMin) * (x - left) / (right - left) : rangeMax;
                g.setColor(new Color(colourOf(v)));
                g.drawLine(x, top + BAR_TOP, x, top + BAR_TOP + BAR_HEIGHT - 1);
            }

            g.setColor(new Color(TEXT_RGB));
            List<Double> ticks = tickValues();
            List<int[]> placed = new ArrayList<>();
            // Ends first, so that round values between give way to them.
            List<Double> order = new ArrayList<>();
            order.add(ticks.get(0));
            order.add(ticks.get(ticks.size() - 1));
            order.addAll(ticks.subList(1, Math.max(1, ticks.size() - 1)));
            int labelBaseline = top + LABEL_TOP + metrics.getAscent();
            for (int i = 0; i < order.size(); i++) {
                double v = order.get(i);
                if (i == 1 && ticks.size() == 1) {
                    continue;
                }
                int x = tickX(v, left, right);
                String label = tickLabel(v);
                int labelWidth = metrics.stringWidth(label);
                int labelLeft;
                if (i == 0 && ticks.size() > 1) {
                    labelLeft = x;
                } else if (i == 1) {
                    labelLeft = x - labelWidth + 1;
                } else {
                    labelLeft = x - labelWidth / 2;
                }
                labelLeft = Math.max(0, Math.min(labelLeft, image.getWidth() - labelWidth));
                int labelRight = labelLeft + labelWidth;
                boolean overlaps = false;
                for (int[] box : placed) {
                    if (labelLeft < box[1] + LABEL_GAP && labelRight + LABEL_GAP > box[0]) {
                        overlaps = true;
                        break;
                    }
                }
                if (overlaps) {
                    continue;
                }
                placed.add(new int[] {labelLeft, labelRight});
                g.drawLine(x, top + BAR_TOP + BAR_HEIGHT, x,
                        top + BAR_TOP + BAR_HEIGHT + TICK_LENGTH - 1);
                g.drawString(label, labelLeft, labelBaseline);
            }
        } finally {
            g.dispose();
        }
    }

    private int tickX(double value, int left, int right) {
        if (!(rangeMax > rangeMin)) {
            return (left + right) / 2;
        }
        double t = (value - rangeMin) / (rangeMax - rangeMin);
        return left + (int) Math.round(t * (right - left));
    }

    /** A round step (1, 2 or 5 times a power of ten; at least 1 when discrete) for about 4 gaps. */
    private double tickStep() {
        double raw = (rangeMax - rangeMin) / 4;
        double magnitude = Math.pow(10, Math.floor(Math.log10(raw)));
        double f = raw / magnitude;
        double nice = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
        double step = nice * magnitude;
        return discrete ? Math.max(1, Math.rint(step)) : step;
    }

    private static int channel(double unit) {
        return (int) Math.round(Math.max(0, Math.min(1, unit)) * 255);
    }

    private static double[] finiteRange(float[] data) {
        double min = Double.POSITIVE_INFINITY;
        double max = Double.NEGATIVE_INFINITY;
        for (float v : data) {
            if (Float.isFinite(v)) {
                min = Math.min(min, v);
                max = Math.max(max, v);
            }
        }
        return min <= max ? new double[] {min, max} : new double[] {0, 0};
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
