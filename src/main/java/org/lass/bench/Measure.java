package org.lass.bench;

import java.io.IOException;
import java.io.PrintStream;
import java.util.Arrays;
import org.lass.metrics.ErrorMetrics;
import org.lass.metrics.ErrorReport;
import org.lass.metrics.Heatmap;
import org.lass.image.ImageBuffer;

/**
 * Bench renders made rows: each render's error against the full-depth reference, the median wall
 * time of repeated renders, and the samples-per-pixel heatmaps written beside the report.
 */
final class Measure {
    private final BenchRunner.Config config;
    private final FullDepthPass pass;
    private final PrintStream log;
    private ImageBuffer stockContrastImage;

    Measure(BenchRunner.Config config, FullDepthPass pass, PrintStream log) {
        this.config = config;
        this.pass = pass;
        this.log = log;
    }

    /** What renders one point of the bench. */
    interface Render {
        Run render();
    }

    /** The image of Sunflow's contrast 0.1 render, once {@link #timed} has rendered it; else null. */
    ImageBuffer stockContrastImage() {
        return stockContrastImage;
    }

    /** Renders {@code repeats} times, keeps the median wall time and the first run's image. */
    BenchRow timed(String method, String settings, Render render, String heatmapName, String size,
                   double trainSeconds) throws IOException {
        BenchText.progress(log, "rendering " + method + " (" + settings + ") x" + config.repeats);
        double[] seconds = new double[config.repeats];
        Run first = null;
        for (int i = 0; i < config.repeats; i++) {
            Run r = render.render();
            seconds[i] = r.wallSeconds();
            if (first == null) {
                first = r;
            }
        }
        Arrays.sort(seconds);
        double median = seconds[seconds.length / 2];
        if (BenchRow.isSunflowDefault(method, settings)) {
            stockContrastImage = first.image();
        }
        if (heatmapName != null) {
            heatmap(heatmapName, first);
        }
        BenchRow base = row(method, settings, first, true, trainSeconds, size);
        return new BenchRow(base.method(), base.settings(), true, base.primarySamplesPerPixel(), base.totalRays(),
            median, base.trainingSeconds(), base.policyShare(), base.rmse(), base.psnr(), base.visibleErrorPixels(),
            base.modelSize());
    }

    /** The row of one render (a replayed one has no rays, wall time or policy share). */
    BenchRow row(String method, String settings, Run r, boolean rendered, double trainSeconds, String size) {
        ErrorReport e = ErrorMetrics.compare(r.image(), pass.reference());
        return new BenchRow(method, settings, rendered, r.primarySamplesPerPixel(),
            rendered ? r.totalRays() : Double.NaN, rendered ? r.wallSeconds() : Double.NaN, trainSeconds,
            rendered ? r.policyShare() : Double.NaN, e.rmse(), e.psnr(), e.visibleErrorPixels(), size, Double.NaN,
            !rendered && pass.orderDependentCache());
    }

    /** Writes heatmaps/NAME.png: the render's primary samples per pixel (nothing for a stock render). */
    void heatmap(String name, Run r) throws IOException {
        int[] spp = r.samplesPerPixel();
        if (spp == null) {
            return;
        }
        int max = 1 << (2 * config.aaMax());
        Heatmap.of(spp, config.width(), config.height(), "primary samples / pixel, " + name).withRange(0, max + 4)
            .writePng(config.out.resolve("heatmaps").resolve(name + ".png"));
    }
}
