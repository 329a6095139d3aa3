package org.lass.bench;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.lass.io.AtomicFile;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.lass.metrics.ErrorMetrics;
import org.lass.metrics.ErrorReport;
import org.lass.metrics.Heatmap;
import org.lass.metrics.ImageBuffer;
import org.lass.metrics.ImageIo;
import org.lass.model.ModelFile;
import org.lass.model.ModelInfo;
import org.lass.model.ModelTarget;
import org.lass.model.RefineClassifier;
import org.lass.sampling.ContrastPolicy;
import org.lass.sampling.FullDepthStore;
import org.lass.sampling.FullPolicy;
import org.lass.sampling.LearnedPolicy;
import org.lass.sampling.OraclePolicy;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.RenderSession;
import org.lass.sampling.TrainingObserver;
import org.lass.scene.LoadedScene;
import org.lass.scene.SceneLoader;
import org.lass.training.ArffStreamWriter;
import org.lass.training.Balance;
import org.lass.training.Trainer;
import org.lass.training.TrainerOptions;
import org.lass.training.TrainingResult;

/**
 * The speed-against-error benchmark: one full-depth pass that records every sample and writes the
 * training sets, then Sunflow's uniform and contrast renders, lass's learned policy with several
 * models and cutoffs, and the oracle, all measured against the full-depth render.
 *
 * <p>Sample counts and errors of the sweeps are replayed from the recorded pass (exact: a replayed
 * render equals a traced one). The main points are also rendered for real, repeated and alternated,
 * and their wall times quoted as medians.
 */
public final class BenchRunner {
    /** Settings of one bench run. */
    public static final class Config {
        public Path scene;
        public Path out;
        public int width = 800;
        public int height = 450;
        public int aaMin = 0;
        public int aaMax = 2;
        public String filter = "gaussian";
        public int threads = 0;
        public int repeats = 3;
        public float[] contrasts = {0.4f, 0.2f, 0.1f, 0.05f, 0.025f, 0.0125f};
        /** Cutoffs on P(refine) swept for class models. */
        public double[] cutoffs = {0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1, 0.05};
        /** Level-0 score thresholds swept for score models (and the oracle), each scaled by levelScale^level. */
        public double[] scoreThresholds = {0.2, 0.1, 0.07, 0.05, 0.035, 0.025, 0.018, 0.012, 0.008, 0.005};
        /** The label threshold's factor per level of the class labels, score decisions and the oracle. */
        public double levelScale = LabelRule.DEFAULT_LEVEL_SCALE;
        /** The level-0 threshold of the class labels. */
        public double classThreshold = 0.05;
        /** The models to train and sweep (see {@link #fullMatrix} and {@link #quickMatrix}). */
        public List<ModelSpec> models = fullMatrix(LabelRule.DEFAULT_LEVEL_SCALE, 0.05);
        public int trainMaxInstances = 100_000;
        public int trainFolds = 3;
        public long seed = 1;

        void validate() {
            if (scene == null || out == null) {
                throw new IllegalArgumentException("bench needs a scene and an output folder");
            }
            if (width < 1 || height < 1) {
                throw new IllegalArgumentException("resolution must be positive, got " + width + "x" + height);
            }
            if (aaMax < 1 || aaMin > aaMax) {
                throw new IllegalArgumentException("bench needs -aa MIN MAX with MAX >= 1 and MIN <= MAX, got "
                    + aaMin + " " + aaMax);
            }
            if (repeats < 1) {
                throw new IllegalArgumentException("repeats must be at least 1");
            }
        }
    }

    /**
     * Every feature set with the three main kinds (J48 on class labels, REPTree on the score
     * unweighted and error-weighted), the ensembles (random forest, boosted REPTrees) and an
     * unbalanced J48 on the context features, and the paper's own rule (paper features, J48, T 0.1, one threshold for all
     * levels) as the baseline the project started from.
     */
    public static List<ModelSpec> fullMatrix(double levelScale, double classThreshold) {
        List<ModelSpec> m = new ArrayList<>();
        for (FeatureSet fs : FeatureSet.values()) {
            Variant cls = new Variant(fs, LabelKind.MEAN, classThreshold, levelScale, ModelTarget.CLASS);
            Variant score = new Variant(fs, LabelKind.MEAN, classThreshold, levelScale, ModelTarget.SCORE);
            m.add(new ModelSpec(J48, Balance.WEIGHT, cls));
            m.add(new ModelSpec("reptree", Balance.NONE, score));
            m.add(new ModelSpec("reptree", Balance.ERROR, score));
        }
        Variant cls = new Variant(FeatureSet.CONTEXT, LabelKind.MEAN, classThreshold, levelScale, ModelTarget.CLASS);
        Variant score = new Variant(FeatureSet.CONTEXT, LabelKind.MEAN, classThreshold, levelScale, ModelTarget.SCORE);
        m.add(new ModelSpec(J48, Balance.NONE, cls));
        m.add(new ModelSpec("rf", Balance.NONE, score));
        m.add(new ModelSpec("boost", Balance.NONE, score));
        m.add(new ModelSpec(J48, Balance.WEIGHT,
            new Variant(FeatureSet.PAPER, LabelKind.MEAN, 0.1, LabelRule.PAPER_LEVEL_SCALE, ModelTarget.CLASS)));
        return m;
    }

    /** The best of each kind: J48 on class labels and REPTree on the score, context features. */
    public static List<ModelSpec> quickMatrix(double levelScale, double classThreshold) {
        Variant cls = new Variant(FeatureSet.CONTEXT, LabelKind.MEAN, classThreshold, levelScale, ModelTarget.CLASS);
        Variant score = new Variant(FeatureSet.CONTEXT, LabelKind.MEAN, classThreshold, levelScale, ModelTarget.SCORE);
        return List.of(new ModelSpec(J48, Balance.WEIGHT, cls), new ModelSpec("reptree", Balance.NONE, score));
    }

    /**
     * The bench's J48: fixed parameters (leaves of at least 25 weighted instances) instead of the
     * trainer's cross-validated C/M grid, which cost a minute per model for no better curve.
     */
    static final String J48 = "j48 -C 0.25 -M 25";

    private final Config config;
    private final PrintStream log;
    private final List<BenchRow> rows = new ArrayList<>();
    private final Map<String, String> notes = new LinkedHashMap<>();
    private LoadedScene scene;
    private Run.Grid grid;
    private ImageBuffer reference;
    private FullDepthStore store;
    private boolean orderDependentCache;

    public BenchRunner(Config config, PrintStream log) {
        config.validate();
        this.config = config;
        this.log = log;
    }

    public List<BenchRow> rows() {
        return rows;
    }

    /** Runs everything and writes results.csv, speed-vs-error.png, heatmaps and README.md into the out folder. */
    public List<BenchRow> run() throws IOException {
        Files.createDirectories(config.out);
        Path work = config.out.resolve("work");
        Files.createDirectories(work);
        scene = SceneLoader.load(config.scene);
        grid = new Run.Grid(config.width, config.height, config.aaMin, config.aaMax, config.filter, config.threads);
        int depth = config.aaMax;
        if ("box".equals(config.filter)) {
            log.println("warning: with the box filter Sunflow uses one grid sample per pixel, so every policy gives the"
                + " same image (see docs/architecture.md)");
        }

        // 1. The full-depth pass: reference image, recorded samples, one training set per variant.
        progress("full-depth pass at aa " + config.aaMin + " " + depth + ", recording samples and training sets");
        store = new FullDepthStore();
        RenderSession full = new RenderSession("full", s -> new FullPolicy()).addObserver(store);
        Map<String, ArffStreamWriter> writers = new LinkedHashMap<>();
        // Variants that differ only in their target share one observer: features and scores are computed once.
        Map<String, List<ArffStreamWriter>> byRule = new LinkedHashMap<>();
        Map<String, Variant> ruleVariant = new LinkedHashMap<>();
        for (ModelSpec spec : config.models) {
            Variant v = spec.variant();
            if (writers.containsKey(v.id())) {
                continue;
            }
            ModelInfo info = ModelInfo.builder().featureSet(v.featureSet()).labelKind(v.label())
                .aaDepths(config.aaMin, depth).threshold(v.threshold()).levelScale(v.levelScale()).target(v.target())
                .trainingScene(config.scene.toString(), scene.contentHash()).build();
            ArffStreamWriter w = new ArffStreamWriter(work.resolve(v.id() + ".arff.gz"), FeatureSchema.of(v.featureSet()),
                info, v.target());
            writers.put(v.id(), w);
            String key = v.featureSet().id() + " " + v.rule();
            byRule.computeIfAbsent(key, k -> new ArrayList<>()).add(w);
            ruleVariant.putIfAbsent(key, v);
        }
        for (Map.Entry<String, List<ArffStreamWriter>> e : byRule.entrySet()) {
            Variant v = ruleVariant.get(e.getKey());
            List<ArffStreamWriter> sinks = e.getValue();
            full.addObserver(new TrainingObserver(FeatureSchema.of(v.featureSet()), v.rule(), (features, score, refine) -> {
                for (ArffStreamWriter w : sinks) {
                    w.write(features, score, refine);
                }
            }));
        }
        Run fullRun;
        long dumpStart = System.nanoTime();
        try {
            fullRun = Run.lass(scene, grid, full);
            for (ArffStreamWriter w : writers.values()) {
                w.close();
            }
        } catch (RuntimeException | IOException e) {
            writers.values().forEach(ArffStreamWriter::abort);
            throw e;
        }
        double dumpSeconds = (System.nanoTime() - dumpStart) / 1e9;
        reference = fullRun.image();
        ImageIo.writePng(reference.toDisplayImage(), config.out.resolve("reference.png"));
        notes.put("full-depth pass with training sets", String.format(Locale.ROOT, "%.1f s", dumpSeconds));
        orderDependentCache = scene.usesOrderDependentCache();
        if (orderDependentCache) {
            String warning = "the scene uses an order-dependent shading cache (irradiance cache): replayed rows"
                + " (source replayed-inexact, the oracle among them) and context-ordered renders are not exact";
            notes.put("warning", warning);
            log.println("warning: " + warning);
        }

        // 2. Real renders of the main points, alternated and repeated: medians of wall time.
        progress("timed renders: uniform aa d d, Sunflow's contrast sweep");
        for (int d = Math.max(0, config.aaMin); d <= depth; d++) {
            int dd = d;
            rows.add(timed("uniform", "aa " + d + " " + d, () -> Run.stock(scene, grid, dd, dd, 0.1f), null, "",
                Double.NaN));
        }
        for (float c : config.contrasts) {
            rows.add(timed("sunflow-contrast", String.format(Locale.ROOT, "aa %d %d, contrast %s", config.aaMin, depth,
                trim(c)), () -> Run.stock(scene, grid, config.aaMin, depth, c), "contrast-" + trim(c), "",
                Double.NaN));
        }
        BenchRow contrast = rows.stream().filter(BenchRow::isSunflowDefault).findFirst().orElseThrow();

        // 3. Train the models.
        Path models = config.out.resolve("models");
        Files.createDirectories(models);
        Map<String, TrainingResult> trained = new LinkedHashMap<>();
        for (ModelSpec spec : config.models) {
            progress("training " + spec.id());
            TrainerOptions opts = new TrainerOptions();
            opts.classifier = spec.classifier();
            opts.balance = spec.balance();
            opts.maxInstances = config.trainMaxInstances;
            opts.folds = config.trainFolds;
            opts.seed = config.seed;
            TrainingResult r = Trainer.trainFromArff(work.resolve(spec.variant().id() + ".arff.gz"),
                models.resolve(spec.id() + ".model"), opts, null);
            trained.put(spec.id(), r);
        }

        // 4. Learned policy: the sweep of each model replayed; the cheapest point reaching Sunflow's
        // contrast 0.1 PSNR rendered once for its wall time and policy share.
        for (ModelSpec spec : config.models) {
            TrainingResult result = trained.get(spec.id());
            RefineClassifier backend = result.model().backend(true);
            double trainSeconds = result.report().totalMillis() / 1000.0;
            String size = modelSize(result.report().modelSize());
            String method = "learned " + spec.id();
            boolean score = backend.predictsScore();
            double[] sweep = score ? config.scoreThresholds : config.cutoffs;
            progress("replaying " + method + " (" + backend.describe() + ") over " + sweep.length
                + (score ? " score thresholds" : " cutoffs"));
            List<BenchRow> replayed = new ArrayList<>();
            for (double cut : sweep) {
                Run r = Run.lass(scene, grid, new RenderSession("learned", policy(spec, backend, cut)).replayFrom(store));
                BenchRow row = row(method, setting(score, cut), r, false, trainSeconds, size);
                rows.add(row);
                replayed.add(row);
            }
            BenchRow cheapest = cheapestReaching(replayed, contrast.psnr());
            if (cheapest != null) {
                double cut = cutOf(cheapest);
                progress("rendering " + method + " at " + cheapest.settings() + ", paired with Sunflow's contrast 0.1,"
                    + " for its wall time");
                // Paired with a stock render right before it, so the ratio is measured side by side.
                double stockSeconds = Run.stock(scene, grid, config.aaMin, config.aaMax, 0.1f).wallSeconds();
                Run r = Run.lass(scene, grid, new RenderSession("learned", policy(spec, backend, cut)));
                BenchRow t = row(method, cheapest.settings() + " (timed)", r, true, trainSeconds, size);
                rows.add(new BenchRow(t.method(), t.settings(), true, t.primarySamplesPerPixel(), t.totalRays(),
                    t.wallSeconds(), t.trainingSeconds(), t.policyShare(), t.rmse(), t.psnr(), t.visibleErrorPixels(),
                    t.modelSize(), stockSeconds));
                if (spec.variant().featureSet() == FeatureSet.CONTEXT && spec.classifier().equals(J48)
                    && spec.balance() == Balance.WEIGHT) {
                    heatmap("learned-" + spec.id(), r);
                }
            }
        }

        // 5. The oracle at each threshold, with the paper's one threshold and with the level scale, replayed.
        for (double scale : new double[] {LabelRule.PAPER_LEVEL_SCALE, config.levelScale}) {
            for (double t : config.scoreThresholds) {
                LabelRule rule = new LabelRule(LabelKind.MEAN, t, scale);
                Run r = Run.lass(scene, grid, new RenderSession("oracle", s -> new OraclePolicy(rule)).replayFrom(store));
                rows.add(row("oracle mean f" + trim(scale), "T " + trim(t), r, false, Double.NaN, ""));
                if (t == 0.05) {
                    heatmap("oracle-mean-f" + trim(scale) + "-t" + trim(t), r);
                }
            }
        }
        headToHead(trained, contrast);
        // Contrast replays share the recorded pass: their images equal the stock renders (a check).
        Run replayedContrast = Run.lass(scene, grid, new RenderSession("contrast", s -> new ContrastPolicy())
            .replayFrom(store));
        heatmap("sunflow-contrast-0.1", replayedContrast);
        notes.put("lass contrast replay vs stock contrast 0.1 (PSNR, must be inf)",
            ErrorMetrics.compare(replayedContrast.image(), stockContrastImage).psnrText());
        writeResults();
        return rows;
    }

    private PolicyFactory policy(ModelSpec spec, RefineClassifier backend, double cut) {
        return LearnedPolicy.factory(FeatureSchema.of(spec.variant().featureSet()), backend, cut,
            spec.variant().levelScale());
    }

    private static String setting(boolean score, double cut) {
        return (score ? "threshold " : "cutoff ") + trim(cut);
    }

    private static double cutOf(BenchRow row) {
        String s = row.settings();
        String number = s.substring(s.indexOf(' ') + 1).split(" ")[0];
        return Double.parseDouble(number);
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

    private ImageBuffer stockContrastImage;

    /**
     * The comparison that matters: the cheapest learned point (model and threshold, from the
     * replays) whose PSNR reaches Sunflow's contrast 0.1, rendered for real alternately with
     * Sunflow's own contrast 0.1 render; medians of wall time and their ratio.
     */
    private void headToHead(Map<String, TrainingResult> trained, BenchRow contrast) throws IOException {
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
        double cut = cutOf(best);
        ModelSpec spec = config.models.stream().filter(m -> m.id().equals(id)).findFirst().orElseThrow();
        RefineClassifier backend = trained.get(id).model().backend(true);
        int n = Math.max(3, 2 * config.repeats - 1);
        progress("head to head: " + best.method() + " at " + best.settings() + " against Sunflow's contrast 0.1, "
            + n + " alternated renders each");
        double[] learnedSeconds = new double[n];
        double[] stockSeconds = new double[n];
        double[] learnedPerSample = new double[n];
        Run learnedRun = null;
        Run stockRun = null;
        for (int i = 0; i < n; i++) {
            stockRun = Run.stock(scene, grid, config.aaMin, config.aaMax, 0.1f);
            stockSeconds[i] = stockRun.wallSeconds();
            learnedRun = Run.lass(scene, grid, new RenderSession("learned", policy(spec, backend, cut)));
            learnedSeconds[i] = learnedRun.wallSeconds();
        }
        Arrays.sort(learnedSeconds);
        Arrays.sort(stockSeconds);
        double l = learnedSeconds[n / 2];
        double c = stockSeconds[n / 2];
        BenchRow lr = row(best.method(), best.settings() + " (head to head)", learnedRun, true,
            best.trainingSeconds(), best.modelSize());
        rows.add(new BenchRow(lr.method(), lr.settings(), true, lr.primarySamplesPerPixel(), lr.totalRays(), l,
            lr.trainingSeconds(), lr.policyShare(), lr.rmse(), lr.psnr(), lr.visibleErrorPixels(), lr.modelSize()));
        BenchRow sr = row("sunflow-contrast", "aa " + config.aaMin + " " + config.aaMax + ", contrast 0.1 (head to head)",
            stockRun, true, Double.NaN, "");
        rows.add(new BenchRow(sr.method(), sr.settings(), true, sr.primarySamplesPerPixel(), sr.totalRays(), c,
            Double.NaN, Double.NaN, sr.rmse(), sr.psnr(), sr.visibleErrorPixels(), ""));
        heatmap("learned-best", learnedRun);
        double sampleRatio = lr.primarySamplesPerPixel() / sr.primarySamplesPerPixel();
        double timeRatio = l / c;
        notes.put("head to head (medians of " + n + " alternated renders)", String.format(Locale.ROOT,
            "%s at %s: %.2f dB with %.3f samples/px in %.2f s; Sunflow contrast 0.1: %.2f dB with %.3f samples/px"
                + " in %.2f s; ratio samples %.3f, wall time %.3f (time per sample %.3f of Sunflow's); model and"
                + " feature share of render time %.2f%%",
            best.method(), best.settings(), lr.psnr(), lr.primarySamplesPerPixel(), l, sr.psnr(),
            sr.primarySamplesPerPixel(), c, sampleRatio, timeRatio, timeRatio / sampleRatio, 100 * lr.policyShare()));
    }

    private interface Render {
        Run render();
    }

    /** Renders {@code repeats} times, keeps the median wall time and the first run's image. */
    private BenchRow timed(String method, String settings, Render render, String heatmapName, String size,
                           double trainSeconds) throws IOException {
        progress("rendering " + method + " (" + settings + ") x" + config.repeats);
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

    private BenchRow row(String method, String settings, Run r, boolean rendered, double trainSeconds, String size) {
        ErrorReport e = ErrorMetrics.compare(r.image(), reference);
        return new BenchRow(method, settings, rendered, r.primarySamplesPerPixel(),
            rendered ? r.stats().totalRays() : Double.NaN, rendered ? r.wallSeconds() : Double.NaN, trainSeconds,
            rendered ? r.policyShare() : Double.NaN, e.rmse(), e.psnr(), e.visibleErrorPixels(), size, Double.NaN,
            !rendered && orderDependentCache);
    }

    private void heatmap(String name, Run r) throws IOException {
        int[] spp = r.samplesPerPixel();
        if (spp == null) {
            return;
        }
        int max = 1 << (2 * config.aaMax);
        Heatmap.of(spp, config.width, config.height, "primary samples / pixel, " + name).withRange(0, max + 4)
            .writePng(config.out.resolve("heatmaps").resolve(name + ".png"));
    }

    private void writeResults() throws IOException {
        StringBuilder csv = new StringBuilder(BenchRow.CSV_HEADER).append('\n');
        for (BenchRow r : rows) {
            csv.append(r.toCsv()).append('\n');
        }
        AtomicFile.writeString(config.out.resolve("results.csv"), csv.toString(), "results");
        SpeedErrorChart.write(rows, config.scene.getFileName().toString(), config.out.resolve("speed-vs-error.png"));
        AtomicFile.writeString(config.out.resolve("README.md"), BenchReport.markdown(config, rows, notes), "bench report");
    }

    private void progress(String what) {
        log.println("[bench] " + what);
        log.flush();
    }

    static String trim(double v) {
        return new java.math.BigDecimal(Double.toString(v)).stripTrailingZeros().toPlainString();
    }

    static String trim(float v) {
        return new java.math.BigDecimal(Float.toString(v)).stripTrailingZeros().toPlainString();
    }

    static String modelSize(Map<String, Object> size) {
        StringBuilder b = new StringBuilder();
        for (Map.Entry<String, Object> e : size.entrySet()) {
            if (b.length() > 0) {
                b.append(' ');
            }
            Object v = e.getValue();
            b.append(e.getKey()).append('=').append(v instanceof Double d && d == Math.rint(d) ? Long.toString(d.longValue()) : v);
        }
        return b.toString();
    }

    /** A training set: feature set, label rule and target (class or score). */
    public record Variant(FeatureSet featureSet, LabelKind label, double threshold, double levelScale,
                          ModelTarget target) {
        public LabelRule rule() {
            return new LabelRule(label, threshold, levelScale);
        }

        public String id() {
            return featureSet.id() + "-" + label.id() + (target == ModelTarget.SCORE ? "-score"
                : "-t" + trim(threshold) + "-f" + trim(levelScale));
        }
    }

    /** One model of the bench: a classifier spec ({@code j48}, {@code reptree}, ...) and a weighting, on a training set. */
    public record ModelSpec(String classifier, Balance balance, Variant variant) {
        public String id() {
            return classifier.split(" ")[0] + "-" + balance.id() + "-" + variant.id();
        }
    }
}
