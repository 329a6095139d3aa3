package org.lass.bench;

import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.geom.Rectangle2D;
import java.math.BigDecimal;
import java.util.ArrayList;
import java.util.List;
import org.jfree.chart.axis.LogAxis;
import org.jfree.chart.axis.NumberTick;
import org.jfree.chart.axis.TickType;
import org.jfree.chart.ui.RectangleEdge;
import org.jfree.chart.ui.TextAnchor;
import org.jfree.data.Range;

/**
 * A base-10 log axis whose ticks sit at round numbers and are labelled as plain numbers: 1, 2, 5,
 * 10, 20, 50 ... rather than JFreeChart's "10^0.35". {@link LogAxis} steps its ticks evenly in the
 * exponent, which puts them at values like 2.24; this axis chooses them from mantissa ladders
 * instead: 1-2-5 when that fits, all of 1..9 or finer (down to steps of 0.1 in the mantissa) when
 * the range is too short for two 1-2-5 ticks, and 1 per decade (or per several decades) when 1-2-5 labels would overlap.
 */
public final class PlainLogAxis extends LogAxis {
    private static final long serialVersionUID = 1L;

    /** Mantissa ladders, densest first; {@link #PREFERRED} is where the search starts. */
    private static final String[][] LADDERS = {
        tenths(),
        {"1", "1.2", "1.5", "2", "2.5", "3", "4", "5", "6", "8"},
        {"1", "2", "3", "4", "5", "6", "7", "8", "9"},
        {"1", "2", "5"},
        {"1"},
    };
    private static final int PREFERRED = 3;
    /** Decades between labelled powers of ten once even one tick per decade is too dense. */
    private static final int[] DECADE_STEPS = {2, 3, 5, 10, 20, 50, 100};
    /** Space kept free between neighbouring labels, in pixels. */
    private static final double GAP = 8;

    /** 1.0, 1.1 ... 9.9: for ranges shorter than a factor of 1.25, so they still get two labels. */
    private static String[] tenths() {
        String[] m = new String[90];
        for (int i = 0; i < m.length; i++) {
            m[i] = BigDecimal.valueOf(10 + i, 1).toPlainString();
        }
        return m;
    }

    public PlainLogAxis(String label) {
        super(label);
        setBase(10);
    }

    @Override
    protected List refreshTicksHorizontal(Graphics2D g2, Rectangle2D dataArea, RectangleEdge edge) {
        TextAnchor anchor = edge == RectangleEdge.TOP ? TextAnchor.BOTTOM_CENTER : TextAnchor.TOP_CENTER;
        return plainTicks(g2, dataArea, edge, anchor, true);
    }

    @Override
    protected List refreshTicksVertical(Graphics2D g2, Rectangle2D dataArea, RectangleEdge edge) {
        TextAnchor anchor = edge == RectangleEdge.RIGHT ? TextAnchor.CENTER_LEFT : TextAnchor.CENTER_RIGHT;
        return plainTicks(g2, dataArea, edge, anchor, false);
    }

    private List<NumberTick> plainTicks(Graphics2D g2, Rectangle2D dataArea, RectangleEdge edge, TextAnchor anchor,
                                        boolean horizontal) {
        Range range = getRange();
        double lower = Math.max(getSmallestValue(), range.getLowerBound());
        double upper = range.getUpperBound();
        List<NumberTick> ticks = new ArrayList<>();
        if (!(lower > 0) || !(upper >= lower) || Double.isInfinite(upper)) {
            return ticks;
        }
        g2.setFont(getTickLabelFont());
        FontMetrics metrics = g2.getFontMetrics();
        List<BigDecimal> chosen = null;
        // Sparser from the preferred ladder until the labels fit.
        for (int i = PREFERRED; i < LADDERS.length && chosen == null; i++) {
            List<BigDecimal> values = values(LADDERS[i], 1, lower, upper);
            if (fits(values, metrics, dataArea, edge, horizontal)) {
                chosen = values;
            }
        }
        for (int k = 0; k < DECADE_STEPS.length && chosen == null; k++) {
            List<BigDecimal> values = values(LADDERS[LADDERS.length - 1], DECADE_STEPS[k], lower, upper);
            if (fits(values, metrics, dataArea, edge, horizontal) || k == DECADE_STEPS.length - 1) {
                chosen = values;
            }
        }
        // Denser when the preferred ladder leaves fewer than two labels, as long as they still fit.
        if (chosen.size() < 2) {
            for (int i = PREFERRED - 1; i >= 0; i--) {
                List<BigDecimal> values = values(LADDERS[i], 1, lower, upper);
                if (!fits(values, metrics, dataArea, edge, horizontal)) {
                    break;
                }
                chosen = values;
                if (values.size() >= 2) {
                    break;
                }
            }
        }
        for (BigDecimal v : chosen) {
            ticks.add(new NumberTick(TickType.MAJOR, v.doubleValue(), BenchText.plain(v), anchor, TextAnchor.CENTER,
                    0.0));
        }
        return ticks;
    }

    /** Mantissa times each power of ten (every {@code decadeStep}th one) that lies in [lower, upper]. */
    static List<BigDecimal> values(String[] mantissas, int decadeStep, double lower, double upper) {
        List<BigDecimal> values = new ArrayList<>();
        int first = (int) Math.floor(Math.log10(lower));
        int last = (int) Math.ceil(Math.log10(upper));
        int start = Math.floorDiv(first, decadeStep) * decadeStep;
        for (int e = start; e <= last; e += decadeStep) {
            for (String m : mantissas) {
                BigDecimal v = new BigDecimal(m).scaleByPowerOfTen(e);
                double d = v.doubleValue();
                if (d >= lower * (1 - 1e-12) && d <= upper * (1 + 1e-12)) {
                    values.add(v);
                }
            }
        }
        return values;
    }

    private boolean fits(List<BigDecimal> values, FontMetrics metrics, Rectangle2D dataArea, RectangleEdge edge,
                         boolean horizontal) {
        for (int i = 1; i < values.size(); i++) {
            double a = valueToJava2D(values.get(i - 1).doubleValue(), dataArea, edge);
            double b = valueToJava2D(values.get(i).doubleValue(), dataArea, edge);
            double need = horizontal
                ? (metrics.stringWidth(BenchText.plain(values.get(i - 1)))
                    + metrics.stringWidth(BenchText.plain(values.get(i)))) / 2.0
                : metrics.getHeight();
            if (Math.abs(b - a) < need + GAP) {
                return false;
            }
        }
        return true;
    }
}
