import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import javax.imageio.ImageIO;
import org.jfree.chart.ChartFactory;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.plot.PlotOrientation;
import org.jfree.chart.plot.ValueMarker;
import org.jfree.chart.plot.XYPlot;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;

/**
 * The plot of docs/results/quality.md from scripts/quality-calibration.sh's CSVs: left, the PSNR
 * reached minus the target, per scene (the band is the 0.5 dB); right, --quality's wall
 * time and samples over Sunflow's rule's at the PSNR it reached (interpolated in the sweep).
 * Run: java -cp "$(cat target/classpath.txt)" scripts/QualityPlot.java out/quality docs/results/images/quality.png
 */
public class QualityPlot {
    public static void main(String[] args) throws Exception {
        Path dir = Path.of(args[0]);
        Map<String, List<double[]>> sweep = new LinkedHashMap<>();
        List<String> swept = Files.readAllLines(dir.resolve("sweep.csv"));
        for (String line : swept.subList(1, swept.size())) {
            String[] f = line.split(",");
            sweep.computeIfAbsent(f[0] + " " + f[1], k -> new ArrayList<>())
                .add(new double[] {Double.parseDouble(f[3]), Double.parseDouble(f[4]), Double.parseDouble(f[5])});
        }
        XYSeriesCollection gap = new XYSeriesCollection();
        XYSeriesCollection ratio = new XYSeriesCollection();
        Map<String, XYSeries> gaps = new LinkedHashMap<>();
        XYSeries time = new XYSeries("wall time");
        XYSeries samples = new XYSeries("samples");
        List<String> lines = Files.readAllLines(dir.resolve("quality.csv"));
        for (String line : lines.subList(1, lines.size())) {
            String[] f = line.split(",");
            String key = f[0] + " " + f[1];
            double target = Double.parseDouble(f[2]);
            double reached = Double.parseDouble(f[3]);
            gaps.computeIfAbsent(key, XYSeries::new).add(target, reached - target);
            double[] rule = at(sweep.get(key), reached);
            if (rule != null) {
                samples.add(target, Double.parseDouble(f[8]) / rule[0]);
                time.add(target, Double.parseDouble(f[9]) / rule[1]);
            }
        }
        gaps.values().forEach(gap::addSeries);
        ratio.addSeries(time);
        ratio.addSeries(samples);
        JFreeChart left = ChartFactory.createScatterPlot("--quality: PSNR reached minus the target", "target (dB)",
            "reached - target (dB)", gap, PlotOrientation.VERTICAL, true, false, false);
        XYPlot lp = left.getXYPlot();
        for (double y : new double[] {-0.5, 0.5}) {
            ValueMarker m = new ValueMarker(y, Color.GRAY, new BasicStroke(1f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER,
                1f, new float[] {4f, 4f}, 0f));
            lp.addRangeMarker(m);
        }
        lp.addRangeMarker(new ValueMarker(0, Color.BLACK, new BasicStroke(1f)));
        // Every pair in view, a miss of many dB too: at least the band and a decibel beyond.
        double low = -1.5;
        double high = 1.5;
        for (XYSeries g : gaps.values()) {
            low = Math.min(low, g.getMinY() - 0.5);
            high = Math.max(high, g.getMaxY() + 0.5);
        }
        lp.getRangeAxis().setRange(low, high);
        JFreeChart right = ChartFactory.createScatterPlot("--quality over the rule at the PSNR it reached", "target (dB)",
            "--quality / rule", ratio, PlotOrientation.VERTICAL, true, false, false);
        right.getXYPlot().addRangeMarker(new ValueMarker(1, Color.BLACK, new BasicStroke(1f)));
        for (JFreeChart c : new JFreeChart[] {left, right}) {
            c.setBackgroundPaint(Color.WHITE);
            c.getXYPlot().setBackgroundPaint(Color.WHITE);
            c.getXYPlot().setRangeGridlinePaint(Color.LIGHT_GRAY);
            c.getXYPlot().setDomainGridlinePaint(Color.LIGHT_GRAY);
        }
        int w = 800;
        int h = 560;
        BufferedImage image = new BufferedImage(2 * w, h, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
        left.draw(g, new Rectangle2D.Double(0, 0, w, h));
        right.draw(g, new Rectangle2D.Double(w, 0, w, h));
        g.dispose();
        Path out = Path.of(args[1]);
        Files.createDirectories(out.toAbsolutePath().getParent());
        ImageIO.write(image, "png", new File(out.toString()));
    }

    /** The rule's samples and time at PSNR p, log-interpolated between the bracketing sweep points, or null. */
    static double[] at(List<double[]> points, double p) {
        if (points == null) {
            return null;
        }
        for (int i = 0; i + 1 < points.size(); i++) {
            double[] a = points.get(i);
            double[] b = points.get(i + 1);
            if ((a[0] - p) * (b[0] - p) <= 0 && a[0] != b[0]) {
                double f = (p - a[0]) / (b[0] - a[0]);
                return new double[] {Math.exp(Math.log(a[1]) + f * (Math.log(b[1]) - Math.log(a[1]))),
                    Math.exp(Math.log(a[2]) + f * (Math.log(b[2]) - Math.log(a[2])))};
            }
        }
        return null;
    }
}
