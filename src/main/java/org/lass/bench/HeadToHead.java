package org.lass.bench;

import java.io.IOException;
import java.io.PrintStream;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.lass.model.RefineClassifier;
import org.lass.sampling.RenderSession;
import org.lass.training.TrainingResult;

/**
 * The comparison that matters: the cheapest learned point (model and threshold, from the
 * replays) whose PSNR reaches Sunflow's contrast 0.1, rendered for real alternately with
 * Sunflow's own contrast 0.1 render; medians of wall time and their ratio.
 */
final class HeadToHead {
    private final BenchRunner.Config config;
    private final Measure measure;
    private final PrintStream log;

    HeadToHead(BenchRunner.Config config, Measure measure, PrintStream log) {
        this.config = config;
        this.measure = measure;
        this.log = log;
    }

    /** Adds the two head-to-head rows to {@code rows} and the comparison to {@code notes}. */
    void compare(List<BenchRow> rows, Map<String, TrainingResult> trained, BenchRow contrast, Map<String, String> notes)
        throws IOException {
        BenchRow best = null;
        for (BenchRow r : rows) {
            if (r.method().startsWith("learned ") && !r.rendered() && r.psnr() >= contrast.psnr()
                && (best == null || r.primarySamplesPerPixel() < best.primarySamplesPerPixel())) {
                best = r;
            }
        }
        if (best == null) {
            notes.put("head to head", "no learned point reached the PSNR of Sunflow's contrast 0.1");
            return;
        }
        String id = best.method().substring("learned ".length());
        double cut = best.cut();
        ModelSpec spec = config.models.stream().filter(m -> m.id().equals(id)).findFirst().orElseThrow();
        RefineClassifier backend = trained.get(id).model().backend(true);
        int n = Math.max(3, 2 * config.repeats - 1);
        BenchText.progress(log, "head to head: " + best.method() + " at " + best.settings()
            + " against Sunflow's contrast 0.1, " + n + " alternated renders each");
        double[] learnedSeconds = new double[n];
        double[] stockSeconds = new double[n];
        Run learnedRun = null;
        Run stockRun = null;
        for (int i = 0; i < n; i++) {
            stockRun = Run.stock(config.scene, config.image, config.aaMin(), config.aaMax(), Run.CONTRAST, log);
            stockSeconds[i] = stockRun.wallSeconds();
            learnedRun = Run.lass(config.scene, config.image, new RenderSession("learned", spec.policy(backend, cut)),
                log);
            learnedSeconds[i] = learnedRun.wallSeconds();
        }
        Arrays.sort(learnedSeconds);
        Arrays.sort(stockSeconds);
        double l = learnedSeconds[n / 2];
        double c = stockSeconds[n / 2];
        BenchRow lr = measure.row(best.method(), best.settings() + " (head to head)", learnedRun, true,
            best.trainingSeconds(), best.modelSize());
        rows.add(new BenchRow(lr.method(), lr.settings(), true, lr.primarySamplesPerPixel(), lr.totalRays(), l,
            lr.trainingSeconds(), lr.policyShare(), lr.rmse(), lr.psnr(), lr.visibleErrorPixels(), lr.modelSize()));
        BenchRow sr = measure.row("sunflow-contrast", "aa " + config.aaMin() + " " + config.aaMax()
            + ", contrast 0.1 (head to head)", stockRun, true, Double.NaN, "");
        rows.add(new BenchRow(sr.method(), sr.settings(), true, sr.primarySamplesPerPixel(), sr.totalRays(), c,
            Double.NaN, Double.NaN, sr.rmse(), sr.psnr(), sr.visibleErrorPixels(), ""));
        measure.heatmap("learned-best", learnedRun);
        double sampleRatio = lr.primarySamplesPerPixel() / sr.primarySamplesPerPixel();
        double timeRatio = l / c;
        notes.put("head to head (medians of " + n + " alternated renders)", String.format(Locale.ROOT,
            "%s at %s: %.2f dB with %.3f samples/px in %.2f s; Sunflow contrast 0.1: %.2f dB with %.3f samples/px"
                + " in %.2f s; ratio samples %.3f, wall time %.3f (time per sample %.3f of Sunflow's); model and"
                + " feature share of render time %.2f%%",
            best.method(), best.settings(), lr.psnr(), lr.primarySamplesPerPixel(), l, sr.psnr(),
            sr.primarySamplesPerPixel(), c, sampleRatio, timeRatio, timeRatio / sampleRatio, 100 * lr.policyShare()));
    }
}
