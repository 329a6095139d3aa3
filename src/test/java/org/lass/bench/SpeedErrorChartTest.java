package org.lass.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.Graphics2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.math.BigDecimal;
import java.nio.file.Files;
import java.nio.file.Path;
import java.text.AttributedCharacterIterator;
import java.util.ArrayList;
import java.util.List;
import javax.imageio.ImageIO;
import org.jfree.chart.ChartRenderingInfo;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.AxisState;
import org.jfree.chart.axis.LogTick;
import org.jfree.chart.axis.ValueAxis;
import org.jfree.chart.axis.ValueTick;
import org.jfree.chart.ui.RectangleEdge;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The speed-against-error chart labels its log axes with plain round numbers (issue 10, part 5). */
class SpeedErrorChartTest {
    @TempDir
    Path folder;

    private static BenchRow row(String method, double spp, double seconds, double psnr) {
        return new BenchRow(method, "s", true, spp, spp * 1e5, seconds, 0, 0.01, 0.01, psnr, 10, "-");
    }

    /** Rows like a bench table's: samples per pixel 1.1 .. 16, wall times 2.3 .. 31 s. */
    private static List<BenchRow> rows() {
        return List.of(
            row("sunflow contrast", 1.1, 2.3, 31.0), row("sunflow contrast", 4.2, 7.9, 41.5),
            row("sunflow contrast", 9.1, 16.4, 47.2), row("lass learned", 3.3, 6.1, 40.1),
            row("lass learned", 7.7, 13.0, 46.8), row("full", 16.0, 31.0, 90.0));
    }

    /** The labels of the major ticks the axis makes when the chart is drawn at this size. */
    private static List<String> tickLabels(JFreeChart chart, int width, int height) {
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        ChartRenderingInfo info = new ChartRenderingInfo();
        chart.draw(g, new Rectangle2D.Double(0, 0, width, height), info);
        Rectangle2D dataArea = info.getPlotInfo().getDataArea();
        ValueAxis axis = chart.getXYPlot().getDomainAxis();
        List<String> labels = new ArrayList<>();
        for (Object o : axis.refreshTicks(g, new AxisState(), dataArea, RectangleEdge.BOTTOM)) {
            ValueTick tick = (ValueTick) o;
            String text = text(tick);
            if (text != null && !text.isEmpty()) {
                labels.add(text);
            }
        }
        g.dispose();
        return labels;
    }

    /** A tick's visible text: JFreeChart's LogAxis keeps it as an attributed string ("10" + superscript). */
    private static String text(ValueTick tick) {
        if (tick instanceof LogTick log && log.getAttributedLabel() != null) {
            StringBuilder s = new StringBuilder();
            AttributedCharacterIterator it = log.getAttributedLabel().getIterator();
            for (char c = it.first(); c != AttributedCharacterIterator.DONE; c = it.next()) {
                s.append(c);
            }
            return s.toString();
        }
        return tick.getText();
    }

    /** Every label a plain decimal whose significant digits are one of {@code mantissas} ("0.05" is "5"). */
    private static void assertPlainRoundNumbers(List<String> labels, String... mantissas) {
        assertTrue(labels.size() >= 2, "at least two labelled ticks: " + labels);
        for (String label : labels) {
            assertTrue(label.matches("\\d+(\\.\\d+)?"), "plain number label, got '" + label + "' in " + labels);
            BigDecimal digits = new BigDecimal(label).stripTrailingZeros();
            String mantissa = digits.movePointLeft(digits.precision() - digits.scale() - 1).toPlainString();
            assertTrue(List.of(mantissas).contains(mantissa), "round tick value, got " + label + " (" + mantissa
                + ") in " + labels);
        }
    }

    @Test
    void samplesAxisIsLabelledOneTwoFive() {
        JFreeChart chart = SpeedErrorChart.chart(rows(), "t", "spp", BenchRow::primarySamplesPerPixel);
        List<String> labels = tickLabels(chart, 900, 620);
        assertPlainRoundNumbers(labels, "1", "2", "5");
        assertTrue(labels.containsAll(List.of("2", "5", "10")), labels.toString());
    }

    @Test
    void timeAxisIsLabelledWithPlainNumbers() {
        JFreeChart chart = SpeedErrorChart.chart(rows(), "t", "seconds", BenchRow::wallSeconds);
        List<String> labels = tickLabels(chart, 900, 620);
        assertPlainRoundNumbers(labels, "1", "2", "5");
        assertTrue(labels.containsAll(List.of("5", "10", "20")), labels.toString());
    }

    @Test
    void aShortRangeStillGetsTwoLabels() {
        List<BenchRow> narrow = List.of(row("a", 12.5, 1, 40), row("a", 14.0, 1, 42), row("b", 15.5, 1, 44));
        List<String> labels = tickLabels(SpeedErrorChart.chart(narrow, "t", "spp", BenchRow::primarySamplesPerPixel),
            900, 620);
        assertPlainRoundNumbers(labels, "1.2", "1.3", "1.4", "1.5", "1.6");
    }

    @Test
    void aWideRangeOnASmallChartThinsToPowersOfTen() {
        List<BenchRow> wide = List.of(row("a", 0.002, 1, 20), row("a", 3, 1, 30), row("a", 40000, 1, 50));
        List<String> labels = tickLabels(SpeedErrorChart.chart(wide, "t", "spp", BenchRow::primarySamplesPerPixel),
            300, 200);
        assertPlainRoundNumbers(labels, "1");
        assertFalse(labels.contains("2"), labels.toString());
    }

    @Test
    void labelsAreShortestPlainDecimals() {
        assertEquals("2", BenchText.plain(new BigDecimal("2").scaleByPowerOfTen(0)));
        assertEquals("20", BenchText.plain(new BigDecimal("2").scaleByPowerOfTen(1)));
        assertEquals("0.05", BenchText.plain(new BigDecimal("5").scaleByPowerOfTen(-2)));
        assertEquals("100000", BenchText.plain(new BigDecimal("1").scaleByPowerOfTen(5)));
    }

    @Test
    void writesThePng() throws Exception {
        Path png = folder.resolve("chart.png");
        SpeedErrorChart.write(rows(), "test", png);
        assertTrue(Files.size(png) > 0);
        assertEquals(1800, ImageIO.read(png.toFile()).getWidth());
    }
}
