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
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.metrics.ErrorMetrics;
import org.lass.metrics.ErrorReport;
import org.lass.metrics.Heatmap;
import org.lass.metrics.ImageBuffer;
import org.lass.metrics.ImageIo;
import org.lass.model.AtomicFiles;
import org.lass.model.ModelFile;
import org.lass.model.ModelInfo;
import org.lass.model.RefineClassifier;
import org.lass.sampling.ContrastPolicy;
import org.lass.sampling.FullDepthStore;
import org.lass.sampling.FullPolicy;
import org.lass.sampling.LearnedPolicy;
import org.lass.sampling.OraclePolicy;
import org.lass.sampling.RenderSession;
import org.lass.sampling.TrainingObserver;
import org.lass.scene.LoadedScene;
import org.lass.scene.SceneLoader;
import org.lass.training.ArffStreamWriter;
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
        /** Label thresholds of the mean label (summed RGB change of the node's mean). */
        public double[] thresholds = {0.1, 0.02};
        /**
         * Thresholds of the mse label: a mean squared error per channel, so on the scale of the
         * square of a per-channel difference (0.03^2 and 0.01^2).
         */
        public double[] mseThresholds = {0.001, 0.0001};
        public double[] cutoffs = {0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1, 0.05};
        public String[] classifiers = {"nb", "j48"};
        public FeatureSet[] featureSets = {FeatureSet.PAPER, FeatureSet.EXTENDED};
        public LabelKind[] labels = {LabelKind.MEAN, LabelKind.MSE};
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

    private final Config config;
    private final PrintStream log;
    private final List<BenchRow> rows = new ArrayList<>();
    private final Map<String, String> notes = new LinkedHashMap<>();
    private LoadedScene scene;
    private Run.Grid grid;
    private ImageBuffer reference;
    private FullDepthStore store;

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
                + " same image (see docs/design.md)");
        }

        // 1. The full-depth pass: reference image, recorded samples, one training set per variant.
        progress("full-depth pass at aa " + config.aaMin + " " + depth + ", recording samples and training sets");
        store = new FullDepthStore();
        RenderSession full = new RenderSession("full", s -> new FullPolicy()).addObserver(store);
        Map<String, ArffStreamWriter> writers = new LinkedHashMap<>();
        Map<String, Variant> variants = new LinkedHashMap<>();
        for (FeatureSet fs : config.featureSets) {
            for (LabelKind label : config.labels) {
                if (fs == FeatureSet.PAPER && label == LabelKind.MSE) {
                    continue; // the paper's features with the paper's label only
                }
                for (double t : label == LabelKind.MSE ? config.mseThresholds : config.thresholds) {
                    Variant v = new Variant(fs, label, t);
                    ModelInfo info = ModelInfo.builder().featureSet(fs).labelKind(label).aaDepths(config.aaMin, depth)
                        .threshold(t).trainingScene(config.scene.toString(), scene.contentHash()).build();
                    ArffStreamWriter w = new ArffStreamWriter(work.resolve(v.id() + ".arff.gz"), FeatureSchema.of(fs),
                        info);
                    writers.put(v.id(), w);
                    variants.put(v.id(), v);
                    full.addObserver(new TrainingObserver(FeatureSchema.of(fs), label, t, w::write));
                }
            }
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

        // 3. Train the models.
        Path models = config.out.resolve("models");
        Files.createDirectories(models);
        Map<String, TrainingResult> trained = new LinkedHashMap<>();
        for (Variant v : variants.values()) {
            for (String classifier : config.classifiers) {
                if (classifier.equals("nb") && v.label() == LabelKind.MSE) {
                    continue; // NB is compared with J48 on the paper's label; keeps the run affordable
                }
                String id = classifier + "-" + v.id();
                progress("training " + id);
                TrainerOptions opts = new TrainerOptions();
                opts.classifier = classifier;
                opts.maxInstances = config.trainMaxInstances;
                opts.folds = config.trainFolds;
                opts.seed = config.seed;
                TrainingResult r = Trainer.trainFromArff(work.resolve(v.id() + ".arff.gz"),
                    models.resolve(id + ".model"), opts, null);
                trained.put(id, r);
            }
        }

        // 4. Learned policy: cutoff sweeps replayed, the default cutoff rendered.
        for (Map.Entry<String, TrainingResult> e : trained.entrySet()) {
            String id = e.getKey();
            ModelFile model = e.getValue().model();
            Variant v = variants.get(id.substring(id.indexOf('-') + 1));
            RefineClassifier backend = model.backend(true);
            double trainSeconds = e.getValue().report().totalMillis() / 1000.0;
            String size = modelSize(e.getValue().report().modelSize());
            String method = "learned " + id;
            progress("replaying " + method + " over " + config.cutoffs.length + " cutoffs");
            for (double cut : config.cutoffs) {
                Run r = Run.lass(scene, grid, new RenderSession("learned",
                    LearnedPolicy.factory(FeatureSchema.of(v.featureSet()), backend, cut)).replayFrom(store));
                rows.add(row(method, "cutoff " + trim(cut), r, false, trainSeconds, size));
            }
            if (id.startsWith("nb-") && !id.equals("nb-extended-mean-t0.02")) {
                continue; // one NB render shows the Weka query path's cost; the rest are replayed
            }
            rows.add(timed(method, "cutoff 0.5", () -> Run.lass(scene, grid, new RenderSession("learned",
                LearnedPolicy.factory(FeatureSchema.of(v.featureSet()), backend, 0.5))), "learned-" + id,
                size, trainSeconds));
        }

        // 5. The oracle at each threshold and label, replayed.
        for (LabelKind label : config.labels) {
            double[] sweep = label == LabelKind.MSE ? new double[] {3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5}
                : new double[] {0.2, 0.1, 0.05, 0.02, 0.01, 0.005};
            for (double t : sweep) {
                Run r = Run.lass(scene, grid, new RenderSession("oracle", s -> new OraclePolicy(label, t))
                    .replayFrom(store));
                rows.add(row("oracle " + label.id(), "T " + trim(t), r, false, Double.NaN, ""));
                if (label == LabelKind.MEAN && (t == 0.1 || t == 0.02)) {
                    heatmap("oracle-" + label.id() + "-t" + trim(t), r);
                }
            }
        }
        headToHead(trained, variants);
        // Contrast replays share the recorded pass: their images equal the stock renders (a check).
        Run replayedContrast = Run.lass(scene, grid, new RenderSession("contrast", s -> new ContrastPolicy())
            .replayFrom(store));
        heatmap("sunflow-contrast-0.1", replayedContrast);
        notes.put("lass contrast replay vs stock contrast 0.1 (PSNR, must be inf)",
            ErrorMetrics.compare(replayedContrast.image(), stockContrastImage).psnrText());
        writeResults();
        return rows;
    }

    private ImageBuffer stockContrastImage;

    /**
     * The comparison that matters: the cheapest learned point (model and cutoff, from the replays)
     * whose PSNR reaches Sunflow's contrast 0.1, rendered for real alternately with Sunflow's own
     * contrast 0.1 render; medians of wall time and their ratio.
     */
    private void headToHead(Map<String, TrainingResult> trained, Map<String, Variant> variants) throws IOException {
        BenchRow contrast = null;
        for (BenchRow r : rows) {
            if (r.isSunflowDefault()) {
                contrast = r;
            }
        }
        BenchRow best = null;
        for (BenchRow r : rows) {
            if (r.method().startsWith("learned ") && !r.rendered() && contrast != null && r.psnr() >= contrast.psnr()
                && (best == null || r.primarySamplesPerPixel() < best.primarySamplesPerPixel())) {
                best = r;
            }
        }
        if (best == null) {
            notes.put("head to head", "no learned point reached the PSNR of Sunflow's contrast 0.1");
            return;
        }
        String id = best.method().substring("learned ".length());
        double cut = Double.parseDouble(best.settings().substring("cutoff ".length()));
        ModelFile model = trained.get(id).model();
        Variant v = variants.get(id.substring(id.indexOf('-') + 1));
        RefineClassifier backend = model.backend(true);
        int n = Math.max(3, 2 * config.repeats - 1);
        progress("head to head: " + best.method() + " at cutoff " + trim(cut) + " against Sunflow's contrast 0.1, "
            + n + " alternated renders each");
        double[] learnedSeconds = new double[n];
        double[] stockSeconds = new double[n];
        Run learnedRun = null;
        Run stockRun = null;
        for (int i = 0; i < n; i++) {
            stockRun = Run.stock(scene, grid, config.aaMin, config.aaMax, 0.1f);
            stockSeconds[i] = stockRun.wallSeconds();
            learnedRun = Run.lass(scene, grid, new RenderSession("learned",
                LearnedPolicy.factory(FeatureSchema.of(v.featureSet()), backend, cut)));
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
        notes.put("head to head (medians of " + n + " alternated renders)", String.format(Locale.ROOT,
            "%s at cutoff %s: %.2f dB with %.3f samples/px in %.2f s; Sunflow contrast 0.1: %.2f dB with %.3f samples/px"
                + " in %.2f s; ratio samples %.3f, wall time %.3f; model share of render time %.2f%%",
            best.method(), trim(cut), lr.psnr(), lr.primarySamplesPerPixel(), l, sr.psnr(), sr.primarySamplesPerPixel(),
            c, lr.primarySamplesPerPixel() / sr.primarySamplesPerPixel(), l / c, 100 * lr.policyShare()));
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
            rendered ? r.policyShare() : Double.NaN, e.rmse(), e.psnr(), e.visibleErrorPixels(), size);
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
        AtomicFiles.writeString(config.out.resolve("results.csv"), csv.toString(), "results");
        SpeedErrorChart.write(rows, config.scene.getFileName().toString(), config.out.resolve("speed-vs-error.png"));
        AtomicFiles.writeString(config.out.resolve("README.md"), BenchReport.markdown(config, rows, notes), "bench report");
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

    /** A training-set variant: feature set, label and threshold. */
    record Variant(FeatureSet featureSet, LabelKind label, double threshold) {
        String id() {
            return featureSet.id() + "-" + label.id() + "-t" + trim(threshold);
        }
    }
}
