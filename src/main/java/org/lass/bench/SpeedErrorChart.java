package org.lass.bench;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.ToDoubleFunction;
import org.jfree.chart.ChartFactory;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.XYPlot;
import org.jfree.chart.renderer.xy.XYLineAndShapeRenderer;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;
import org.lass.image.ImageIo;

/**
 * PSNR against primary samples per pixel and against wall time, one curve per method family, with
 * the Pareto front over all points drawn as a dashed black line.
 */
public final class SpeedErrorChart {
    private static final Color[] PALETTE = {
        new Color(0x1f, 0x4e, 0x9c), new Color(0xd6, 0x27, 0x28), new Color(0x2c, 0xa0, 0x2c),
        new Color(0xff, 0x7f, 0x0e), new Color(0x94, 0x67, 0xbd), new Color(0x8c, 0x56, 0x4b),
        new Color(0xe3, 0x77, 0xc2), new Color(0x17, 0xbe, 0xcf), new Color(0xbc, 0xbd, 0x22),
        new Color(0x7f, 0x7f, 0x7f), new Color(0x39, 0x3b, 0x79), new Color(0x63, 0x79, 0x39),
    };

    private SpeedErrorChart() {
    }

    /** Writes both panels side by side into one PNG. */
    public static void write(List<BenchRow> rows, String title, Path target) throws IOException {
        JFreeChart samples = chart(rows, title + ": PSNR against primary samples per pixel",
            "primary samples per pixel (log)", BenchRow::primarySamplesPerPixel);
        List<BenchRow> timed = new ArrayList<>();
        for (BenchRow r : rows) {
            if (r.rendered() && Double.isFinite(r.wallSeconds())) {
                timed.add(r);
            }
        }
        JFreeChart time = chart(timed, title + ": PSNR against wall time (rendered points)",
            "wall time, seconds (log)", BenchRow::wallSeconds);
        int w = 900;
        int h = 620;
        BufferedImage image = new BufferedImage(2 * w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        samples.draw(g, new java.awt.geom.Rectangle2D.Double(0, 0, w, h));
        time.draw(g, new java.awt.geom.Rectangle2D.Double(w, 0, w, h));
        g.dispose();
        ImageIo.writePng(image, target);
    }

    /** One panel: PSNR against {@code cost} on a log axis labelled with plain numbers. */
    static JFreeChart chart(List<BenchRow> rows, String title, String xLabel, ToDoubleFunction<BenchRow> cost) {
        Map<String, List<BenchRow>> families = new LinkedHashMap<>();
        for (BenchRow r : rows) {
            if (Double.isFinite(r.psnr()) && cost.applyAsDouble(r) > 0) {
                families.computeIfAbsent(r.method(), k -> new ArrayList<>()).add(r);
            }
        }
        XYSeriesCollection data = new XYSeriesCollection();
        for (Map.Entry<String, List<BenchRow>> e : families.entrySet()) {
            XYSeries s = new XYSeries(e.getKey(), false, true);
            List<BenchRow> points = new ArrayList<>(e.getValue());
            points.sort(Comparator.comparingDouble(cost));
            for (BenchRow r : points) {
                s.add(cost.applyAsDouble(r), r.psnr());
            }
            data.addSeries(s);
        }
        List<BenchRow> finite = new ArrayList<>();
        families.values().forEach(finite::addAll);
        XYSeries front = new XYSeries("Pareto front", false, true);
        for (BenchRow r : Pareto.front(finite, cost, BenchRow::psnr)) {
            front.add(cost.applyAsDouble(r), r.psnr());
        }
        data.addSeries(front);

        JFreeChart chart = ChartFactory.createXYLineChart(title, xLabel, "PSNR against full depth, dB", data,
            PlotOrientation.VERTICAL, true, false, false);
        chart.getTitle().setFont(new Font("SansSerif", Font.BOLD, 14));
        XYPlot plot = chart.getXYPlot();
        plot.setBackgroundPaint(Color.WHITE);
        plot.setDomainGridlinePaint(new Color(0xdd, 0xdd, 0xdd));
        plot.setRangeGridlinePaint(new Color(0xdd, 0xdd, 0xdd));
        PlainLogAxis x = new PlainLogAxis(xLabel);
        x.setSmallestValue(1e-3);
        plot.setDomainAxis(x);
        XYLineAndShapeRenderer renderer = new XYLineAndShapeRenderer(true, true);
        for (int i = 0; i < data.getSeriesCount() - 1; i++) {
            renderer.setSeriesPaint(i, PALETTE[i % PALETTE.length]);
            renderer.setSeriesStroke(i, new BasicStroke(1.6f));
        }
        int last = data.getSeriesCount() - 1;
        renderer.setSeriesPaint(last, Color.BLACK);
        renderer.setSeriesShapesVisible(last, false);
        renderer.setSeriesStroke(last, new BasicStroke(2.2f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f,
            new float[] {7f, 5f}, 0f));
        plot.setRenderer(renderer);
        return chart;
    }
}
