package org.lass.metrics;

import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;

/**
 * The legend strip under a heatmap's data: a title, a colour bar over the scale's range, and tick
 * labels at the range ends and at round values between that do not overlap them. It only draws
 * into a {@link BufferedImage}, so it works headless.
 */
final class HeatmapLegend {
    /** Height in pixels of the strip. */
    static final int HEIGHT = 56;

    private static final int FONT_SIZE = 12;
    private static final int BAR_MARGIN = 8;
    private static final int TITLE_TOP = 3;
    private static final int BAR_TOP = 20;
    private static final int BAR_HEIGHT = 12;
    private static final int TICK_LENGTH = 4;
    private static final int LABEL_TOP = BAR_TOP + BAR_HEIGHT + TICK_LENGTH + 1;
    private static final int LABEL_GAP = 6;
    static final int BACKGROUND_RGB = 0xffffff;
    private static final int TEXT_RGB = 0x202020;

    private HeatmapLegend() {
    }

    /** Left end of the colour bar, in image pixels. */
    static int barLeft() {
        return BAR_MARGIN;
    }

    /** Right end (inclusive) of the colour bar in an image {@code imageWidth} wide. */
    static int barRight(int imageWidth) {
        return imageWidth - BAR_MARGIN - 1;
    }

    /** A row through the middle of the colour bar of a legend starting at row {@code top}. */
    static int barMiddleRow(int top) {
        return top + BAR_TOP + BAR_HEIGHT / 2;
    }

    /** Draws the legend across the whole width of {@code image}, from row {@code top} down. */
    static void draw(BufferedImage image, int top, ColourScale scale, String title) {
        Graphics2D g = image.createGraphics();
        try {
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING,
                    RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setColor(new Color(BACKGROUND_RGB));
            g.fillRect(0, top, image.getWidth(), HEIGHT);
            g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, FONT_SIZE));
            FontMetrics metrics = g.getFontMetrics();
            g.setColor(new Color(TEXT_RGB));
            g.drawString(title, BAR_MARGIN, top + TITLE_TOP + metrics.getAscent());

            int left = barLeft();
            int right = barRight(image.getWidth());
            for (int x = left; x <= right; x++) {
                g.setColor(new Color(scale.colourOf(scale.valueAt(x, left, right))));
                g.drawLine(x, top + BAR_TOP, x, top + BAR_TOP + BAR_HEIGHT - 1);
            }

            g.setColor(new Color(TEXT_RGB));
            drawTicks(g, metrics, image.getWidth(), top, scale, left, right);
        } finally {
            g.dispose();
        }
    }

    /** Tick marks and labels; the ends first, so that round values between give way to them. */
    private static void drawTicks(Graphics2D g, FontMetrics metrics, int imageWidth, int top, ColourScale scale,
            int left, int right) {
        List<Double> ticks = scale.tickValues();
        List<int[]> placed = new ArrayList<>();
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
            int x = scale.position(v, left, right);
            String label = scale.tickLabel(v);
            int labelWidth = metrics.stringWidth(label);
            int labelLeft;
            if (i == 0 && ticks.size() > 1) {
                labelLeft = x;
            } else if (i == 1) {
                labelLeft = x - labelWidth + 1;
            } else {
                labelLeft = x - labelWidth / 2;
            }
            labelLeft = Math.max(0, Math.min(labelLeft, imageWidth - labelWidth));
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
            g.drawLine(x, top + BAR_TOP + BAR_HEIGHT, x, top + BAR_TOP + BAR_HEIGHT + TICK_LENGTH - 1);
            g.drawString(label, labelLeft, labelBaseline);
        }
    }
}
