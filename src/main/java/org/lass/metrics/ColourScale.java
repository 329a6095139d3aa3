package org.lass.metrics;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;

/**
 * How a heatmap's values become colours and legend labels: the range [min, max] (taken from the
 * finite data, or fixed to compare several maps), whether values are integers, the colour of a value
 * on {@link ColourRamp}, and the tick values and labels of the legend.
 *
 * @param min the low end of the range
 * @param max the high end of the range (equal to min when the data holds one value)
 * @param discrete whether values are integers: each has one colour, ticks are integers
 * @param fixed whether the range was fixed rather than taken from the data
 */
record ColourScale(double min, double max, boolean discrete, boolean fixed) {
    /** Colour of non-finite values: a grey that the ramp never produces. */
    static final int NON_FINITE_RGB = 0x808080;

    /** The range of the finite values (0 to 0 when there are none), not fixed. */
    static ColourScale ofData(float[] values, boolean discrete) {
        double low = Double.POSITIVE_INFINITY;
        double high = Double.NEGATIVE_INFINITY;
        for (float v : values) {
            if (Float.isFinite(v)) {
                low = Math.min(low, v);
                high = Math.max(high, v);
            }
        }
        return low <= high ? new ColourScale(low, high, discrete, false) : new ColourScale(0, 0, discrete, false);
    }

    ColourScale withDiscrete(boolean discreteValues) {
        return new ColourScale(min, max, discreteValues, fixed);
    }

    /** The packed RGB colour a data value is drawn in; values outside the range take the end colours. */
    int colourOf(double value) {
        if (!Double.isFinite(value)) {
            return NON_FINITE_RGB;
        }
        double v = discrete ? Math.rint(value) : value;
        double t;
        if (v >= max) {
            t = 1;
        } else if (v <= min) {
            t = 0;
        } else {
            t = (v - min) / (max - min);
        }
        return ColourRamp.rgb(t);
    }

    /**
     * The values the legend labels, in increasing order: the range ends and round values
     * between them (integers when discrete). One value when the range is a single value.
     */
    List<Double> tickValues() {
        List<Double> ticks = new ArrayList<>();
        ticks.add(min);
        if (max > min) {
            double step = tickStep();
            long first = (long) Math.floor(min / step) + 1;
            // At most a dozen candidates: the step gives about four gaps.
            for (long i = first; i * step < max && i - first < 12; i++) {
                double v = i * step;
                // Skip round values that would sit almost on an end.
                if (v - min > step * 0.25 && max - v > step * 0.25) {
                    ticks.add(v);
                }
            }
            ticks.add(max);
        }
        return Collections.unmodifiableList(ticks);
    }

    /** The legend text for a tick value. */
    String tickLabel(double value) {
        if (discrete && value == Math.rint(value)) {
            return Long.toString((long) value);
        }
        int decimals = max > min
                ? Math.max(0, -(int) Math.floor(Math.log10(tickStep()) + 1e-9)) : 2;
        if (value == min || value == max) {
            decimals++; // range ends are arbitrary numbers, show one more digit
        }
        return String.format(Locale.ROOT, "%." + Math.min(decimals, 8) + "f", value);
    }

    /** Where on a bar from {@code left} to {@code right} (pixels) a value sits; the middle for a single value. */
    int position(double value, int left, int right) {
        if (!(max > min)) {
            return (left + right) / 2;
        }
        double t = (value - min) / (max - min);
        return left + (int) Math.round(t * (right - left));
    }

    /** The value at pixel {@code x} of a bar from {@code left} to {@code right}. */
    double valueAt(int x, int left, int right) {
        return right > left ? min + (max - min) * (x - left) / (right - left) : max;
    }

    /** A round step (1, 2 or 5 times a power of ten; at least 1 when discrete) for about 4 gaps. */
    private double tickStep() {
        double raw = (max - min) / 4;
        double magnitude = Math.pow(10, Math.floor(Math.log10(raw)));
        double f = raw / magnitude;
        double nice = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
        double step = nice * magnitude;
        return discrete ? Math.max(1, Math.rint(step)) : step;
    }
}
