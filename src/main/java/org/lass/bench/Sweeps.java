package org.lass.bench;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.lass.metrics.ErrorMetrics;
import org.lass.model.RefineClassifier;
import org.lass.sampling.ContrastPolicy;
import org.lass.sampling.FullDepthStore;
import org.lass.sampling.OraclePolicy;
import org.lass.sampling.Policies;
import org.lass.sampling.RenderSession;
import org.lass.training.Balance;
import org.lass.training.Trainer;
import org.lass.training.TrainerOptions;
import org.lass.training.TrainingResult;

/**
 * The bench's grid of renders, each made a row: Sunflow's uniform depths and contrast sweep
 * rendered and timed; each model trained, its cutoffs (or score thresholds) replayed and its
 * cheapest point reaching Sunflow's contrast 0.1 rendered for its wall time; the oracle's
 * thresholds replayed; and lass's contrast replay checked against Sunflow's own render.
 */
final class Sweeps {
    private final BenchRunner.Config config;
    private final FullDepthStore store;
    private final Measure measure;
    private final PrintStream log;
    private final List<BenchRow> rows = new ArrayList<>();

    Sweeps(BenchRunner.Config config, FullDepthStore store, Measure measure, PrintStream log) {
        this.config = config;
        this.store = store;
        this.measure = measure;
        this.log = log;
    }

    /** The rows so far, in the order they were made. */
    List<BenchRow> rows() {
        return rows;
    }

    /** Real renders of Sunflow's points, repeated: uniform depths and the contrast sweep. Returns contrast 0.1's row. */
    BenchRow stock() throws IOException {
        int depth = config.aaMax();
        BenchText.progress(log, "timed renders: uniform aa d d, Sunflow's contrast sweep");
        for (int d = Math.max(0, config.aaMin()); d <= depth; d++) {
            int dd = d;
            rows.add(measure.timed("uniform", "aa " + d + " " + d, () -> stock(dd, dd, Run.CONTRAST), null, "",
                Double.NaN));
        }
        for (float c : config.contrasts) {
            rows.add(measure.timed("sunflow-contrast", String.format(Locale.ROOT, "aa %d %d, contrast %s",
                config.aaMin(), depth, BenchText.trim(c)), () -> stock(config.aaMin(), depth, c),
                "contrast-" + BenchText.trim(c), "", Double.NaN));
        }
        return rows.stream().filter(BenchRow::isSunflowDefault).findFirst().orElseThrow();
    }

    /** Trains every model of the bench on its variant's training set; by model id. */
    Map<String, TrainingResult> train(Path work) throws IOException {
        Path models = config.out.resolve("models");
        Files.createDirectories(models);
        Map<String, TrainingResult> trained = new LinkedHashMap<>();
        for (ModelSpec spec : config.models) {
            BenchText.progress(log, "training " + spec.id());
            TrainerOptions opts = config.trainerOptions(spec);
            TrainingResult r = Trainer.trainFromArff(work.resolve(spec.variant().id() + ".arff.gz"),
                models.resolve(spec.id() + ".model"), opts, null);
            trained.put(spec.id(), r);
        }
        return trained;
    }

    /**
     * Each model's sweep replayed; the cheapest point reaching the PSNR of {@code contrast}
     * rendered once, paired with a stock render right before it, for its wall time and policy share.
     */
    void learned(Map<String, TrainingResult> trained, BenchRow contrast) throws IOException {
        for (ModelSpec spec : config.models) {
            TrainingResult result = trained.get(spec.id());
            RefineClassifier backend = result.model().backend(true);
            double trainSeconds = result.report().totalMillis() / 1000.0;
            String size = BenchText.modelSize(result.report().modelSize());
            String method = "learned " + spec.id();
            boolean score = backend.predictsScore();
            double[] sweep = score ? config.scoreThresholds : config.cutoffs;
            BenchText.progress(log, "replaying " + method + " (" + backend.describe() + ") over " + sweep.length
                + (score ? " score thresholds" : " cutoffs"));
            List<BenchRow> replayed = new ArrayList<>();
            for (double cut : sweep) {
                Run r = lass(new RenderSession("learned", spec.policy(backend, cut)).replayFrom(store));
                BenchRow row = measure.row(method, (score ? "threshold " : "cutoff ") + BenchText.trim(cut), r, false,
                    trainSeconds, size);
                rows.add(row);
                replayed.add(row);
            }
            BenchRow cheapest = cheapestReaching(replayed, contrast.psnr());
            if (cheapest != null) {
                double cut = cheapest.cut();
                BenchText.progress(log, "rendering " + method + " at " + cheapest.settings()
                    + ", paired with Sunflow's contrast 0.1, for its wall time");
                // Paired with a stock render right before it, so the ratio is measured side by side.
                double stockSeconds = stock(config.aaMin(), config.aaMax(), Run.CONTRAST).wallSeconds();
                Run r = lass(new RenderSession("learned", spec.policy(backend, cut)));
                BenchRow t = measure.row(method, cheapest.settings() + " (timed)", r, true, trainSeconds, size);
                rows.add(new BenchRow(t.method(), t.settings(), true, t.primarySamplesPerPixel(), t.totalRays(),
                    t.wallSeconds(), t.trainingSeconds(), t.policyShare(), t.rmse(), t.psnr(), t.visibleErrorPixels(),
                    t.modelSize(), stockSeconds));
                if (spec.variant().featureSet() == FeatureSet.CONTEXT && spec.classifier().equals(BenchRunner.J48)
                    && spec.balance() == Balance.WEIGHT) {
                    measure.heatmap("learned-" + spec.id(), r);
                }
            }
        }
    }

    /** The oracle at each threshold, with the paper's one threshold and with the level scale, replayed. */
    void oracle() throws IOException {
        for (double scale : new double[] {LabelRule.PAPER_LEVEL_SCALE, config.levelScale}) {
            for (double t : config.scoreThresholds) {
                LabelRule rule = new LabelRule(LabelKind.MEAN, t, scale);
                Run r = Run.oracle(config.scene, config.image, rule,
                    new RenderSession("oracle", s -> new OraclePolicy(rule)).replayFrom(store), log);
                rows.add(measure.row("oracle mean f" + BenchText.trim(scale), "T " + BenchText.trim(t), r, false,
                    Double.NaN, ""));
                if (t == 0.05) {
                    measure.heatmap("oracle-mean-f" + BenchText.trim(scale) + "-t" + BenchText.trim(t), r);
                }
            }
        }
    }

    /** Contrast replays share the recorded pass: their images equal the stock renders (a check, noted). */
    void checkContrastReplay(Map<String, String> notes) throws IOException {
        RenderSession session = RenderSession.builtIn(Policies.CONTRAST, null).replayFrom(store);
        Run replayedContrast = lass(session);
        measure.heatmap("sunflow-contrast-0.1", replayedContrast);
        notes.put("lass contrast replay vs stock contrast 0.1 (PSNR, must be inf)",
            ErrorMetrics.compare(replayedContrast.image(), measure.stockContrastImage()).psnrText());
        if (session.settings().samplesPerPoint > 1) {
            ownCoverageContrasts();
        }
    }

    /**
     * With several rays a sample, Sunflow's rule keeps a filled point's coverage when it traces the
     * point later, and its front bends (docs/robustness.md): the same rule with each traced point's
     * own coverage, replayed at every contrast of the sweep, is the front a policy of lass should
     * also be read against (lass's other policies trace with their points' own coverage).
     */
    private void ownCoverageContrasts() throws IOException {
        BenchText.progress(log, "replaying the rule with each traced point's own coverage (samples > 1)");
        for (float c : config.contrasts) {
            Run r = lass(new RenderSession("contrast", ContrastPolicy.scaled(c / Run.CONTRAST)).replayFrom(store));
            rows.add(measure.row(OWN_COVERAGE, String.format(Locale.ROOT, "aa %d %d, contrast %s", config.aaMin(),
                config.aaMax(), BenchText.trim(c)), r, false, Double.NaN, ""));
        }
    }

    /** The rows of Sunflow's rule replayed without its coverage quirk. */
    static final String OWN_COVERAGE = "contrast, own coverage";

    private Run stock(int aaMin, int aaMax, float contrast) {
        return Run.stock(config.scene, config.image, aaMin, aaMax, contrast, log);
    }

    private Run lass(RenderSession session) {
        return Run.lass(config.scene, config.image, session, log);
    }

    private static BenchRow cheapestReaching(List<BenchRow> candidates, double psnr) {
        BenchRow best = null;
        for (BenchRow r : candidates) {
            if (r.psnr() >= psnr && (best == null || r.primarySamplesPerPixel() < best.primarySamplesPerPixel())) {
                best = r;
            }
        }
        return best;
    }
}
