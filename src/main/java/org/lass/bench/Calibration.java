package org.lass.bench;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.lass.metrics.ErrorMetrics;
import org.lass.metrics.ErrorReport;
import org.lass.image.ImageBuffer;
import org.lass.model.ModelFile;
import org.lass.render.ImageSettings;
import org.lass.sampling.FullDepthStore;
import org.lass.sampling.FullPolicy;
import org.lass.sampling.LearnedPolicy;
import org.lass.sampling.OraclePolicy;
import org.lass.sampling.Policies;
import org.lass.sampling.RenderSession;

/**
 * The paper's other promise, calibration: does one fixed setting give the same quality on every
 * scene? For each shipped scene, Sunflow's contrast 0.1 against lass's learned policy with that
 * scene's T = 0.02 model (cutoff 0.5) and the oracle at T = 0.02, all replayed from one recorded
 * full-depth pass per scene; PSNR and the share of visible-error pixels, and their spread.
 */
public final class Calibration {
    /** A scene at the resolution its model was trained at. */
    public record SceneSpec(Path scene, Path model, int width, int height) {
    }

    /** One scene's figures for one method. */
    public record Point(String scene, String method, double samplesPerPixel, double psnr, double visibleShare) {
    }

    private Calibration() {
    }

    public static List<Point> run(List<SceneSpec> specs, PrintStream log) throws IOException {
        List<Point> points = new ArrayList<>();
        for (SceneSpec spec : specs) {
            if (!Files.isRegularFile(spec.model())) {
                throw new IOException("model not found: " + spec.model() + " (train it with scripts/train-models.sh)");
            }
            String name = spec.scene().getFileName().toString();
            log.println("[calibration] " + name + " at " + spec.width() + "x" + spec.height());
            ModelFile model = ModelFile.load(spec.model());
            ImageSettings image = ImageSettings.SCENE.withResolution(spec.width(), spec.height()).withAntiAliasing(0, 2)
                .withFilter("gaussian").withThreads(0);
            model.checkFits(0, 2, null, null, null);
            FullDepthStore store = new FullDepthStore();
            Path file = spec.scene();
            ImageBuffer reference = Run.lass(file, image, new RenderSession("full", s -> new FullPolicy())
                .addObserver(store), log).image();
            points.add(point(name, "Sunflow contrast 0.1", Run.lass(file, image,
                RenderSession.builtIn(Policies.CONTRAST, null).replayFrom(store), log), reference));
            points.add(point(name, "lass learned, J48 T 0.02, cutoff 0.5", Run.lass(file, image,
                new RenderSession("learned", LearnedPolicy.factory(model.schema(), model.backend(true), 0.5))
                    .replayFrom(store), log), reference));
            LabelRule rule = new LabelRule(LabelKind.MEAN, 0.02, LabelRule.PAPER_LEVEL_SCALE);
            points.add(point(name, "oracle, T 0.02", Run.oracle(file, image, rule,
                new RenderSession("oracle", s -> new OraclePolicy(rule)).replayFrom(store), log), reference));
        }
        return points;
    }

    private static Point point(String scene, String method, Run run, ImageBuffer reference) {
        ErrorReport e = ErrorMetrics.compare(run.image(), reference);
        return new Point(scene, method, run.primarySamplesPerPixel(), e.psnr(),
            (double) e.visibleErrorPixels() / e.pixels());
    }

    public static String markdown(List<Point> points) {
        StringBuilder md = new StringBuilder();
        md.append("| scene | method | samples/px | PSNR dB | visible-error pixels |\n|---|---|---:|---:|---:|\n");
        for (Point p : points) {
            md.append(String.format(Locale.ROOT, "| %s | %s | %.3f | %s | %.3f%% |%n", p.scene(), p.method(),
                p.samplesPerPixel(), Double.isInfinite(p.psnr()) ? "inf" : String.format(Locale.ROOT, "%.2f", p.psnr()),
                100 * p.visibleShare()));
        }
        md.append("\nSpread across scenes (standard deviation; range):\n\n");
        md.append("| method | PSNR sd dB | PSNR range dB | visible share sd | visible share range |\n|---|---:|---:|---:|---:|\n");
        List<String> methods = points.stream().map(Point::method).distinct().toList();
        for (String m : methods) {
            double[] psnr = points.stream().filter(p -> p.method().equals(m)).mapToDouble(Point::psnr)
                .filter(Double::isFinite).toArray();
            double[] vis = points.stream().filter(p -> p.method().equals(m)).mapToDouble(Point::visibleShare).toArray();
            md.append(String.format(Locale.ROOT, "| %s | %.2f | %.2f | %.3f%% | %.3f%% |%n", m, sd(psnr), range(psnr),
                100 * sd(vis), 100 * range(vis)));
        }
        return md.toString();
    }

    static double sd(double[] v) {
        if (v.length < 2) {
            return 0;
        }
        double mean = 0;
        for (double x : v) {
            mean += x;
        }
        mean /= v.length;
        double s = 0;
        for (double x : v) {
            s += (x - mean) * (x - mean);
        }
        return Math.sqrt(s / (v.length - 1));
    }

    static double range(double[] v) {
        double lo = Double.POSITIVE_INFINITY;
        double hi = Double.NEGATIVE_INFINITY;
        for (double x : v) {
            lo = Math.min(lo, x);
            hi = Math.max(hi, x);
        }
        return v.length == 0 ? 0 : hi - lo;
    }
}
