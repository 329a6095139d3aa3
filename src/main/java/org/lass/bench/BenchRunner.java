package org.lass.bench;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.lass.features.FeatureSet;
import org.lass.features.LabelRule;
import org.lass.model.ModelTarget;
import org.lass.render.Checks;
import org.lass.render.ImageSettings;
import org.lass.render.TrainingSettings;
import org.lass.scene.LoadedScene;
import org.lass.scene.SceneLoader;
import org.lass.training.Balance;
import org.lass.training.RenderDefaults;
import org.lass.training.TrainerOptions;
import org.lass.training.TrainingResult;

/**
 * The speed-against-error benchmark: its settings ({@link Config}, the model matrices) and its
 * steps in order. One full-depth pass records every sample and writes the training sets
 * ({@link FullDepthPass}); then Sunflow's uniform and contrast renders, lass's learned policy with
 * several models and cutoffs, and the oracle ({@link Sweeps}), and the head-to-head comparison
 * ({@link HeadToHead}), all measured against the full-depth render ({@link Measure}) and written
 * out by {@link BenchReport}.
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
        /**
         * The image every render shares: size, anti-aliasing depths (aa MAX MAX is the reference),
         * filter and threads; each render sets its sampler, contrast and depths on top ({@link Run}).
         */
        public ImageSettings image = ImageSettings.SCENE.withResolution(800, 450).withAntiAliasing(0, 2)
            .withFilter("gaussian").withThreads(0);
        /**
         * Folds, seed, instance limit and J48 selection of every model's training; each model brings
         * its own classifier and balance ({@link ModelSpec}), so those two are not read here.
         */
        public TrainingSettings training = new TrainingSettings(null, 3, RenderDefaults.SEED, RenderDefaults.BALANCE,
            100_000, true, null, null);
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

        int width() {
            return image.width();
        }

        int height() {
            return image.height();
        }

        int aaMin() {
            return image.aaMin();
        }

        int aaMax() {
            return image.aaMax();
        }

        /** The trainer's settings of {@code spec}: its classifier and balance, the bench's folds, seed and limit. */
        TrainerOptions trainerOptions(ModelSpec spec) {
            return Checks.trainerOptions(spec.classifier(), training.folds(), training.seed(),
                training.maxInstances(), spec.balance(), training.selectJ48(), RenderDefaults.CUTOFF,
                spec.variant().target());
        }

        void validate() {
            if (scene == null || out == null) {
                throw new IllegalArgumentException("bench needs a scene and an output folder");
            }
            if (image.width() == null || image.aaMin() == null || image.filter() == null
                || training.maxInstances() == null) {
                throw new IllegalArgumentException("bench needs a resolution, -aa MIN MAX, a filter and an instance"
                    + " limit");
            }
            if (width() < 1 || height() < 1) {
                throw new IllegalArgumentException("resolution must be positive, got " + width() + "x" + height());
            }
            if (aaMax() < 1 || aaMin() > aaMax()) {
                throw new IllegalArgumentException("bench needs -aa MIN MAX with MAX >= 1 and MIN <= MAX, got "
                    + aaMin() + " " + aaMax());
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
            Variant cls = new Variant(fs, RenderDefaults.LABEL, classThreshold, levelScale, ModelTarget.CLASS);
            Variant score = new Variant(fs, RenderDefaults.LABEL, classThreshold, levelScale, ModelTarget.SCORE);
            m.add(new ModelSpec(J48, Balance.WEIGHT, cls));
            m.add(new ModelSpec("reptree", Balance.NONE, score));
            m.add(new ModelSpec("reptree", Balance.ERROR, score));
        }
        Variant cls = new Variant(RenderDefaults.FEATURES, RenderDefaults.LABEL, classThreshold, levelScale, ModelTarget.CLASS);
        Variant score = new Variant(RenderDefaults.FEATURES, RenderDefaults.LABEL, classThreshold, levelScale, ModelTarget.SCORE);
        m.add(new ModelSpec(J48, Balance.NONE, cls));
        m.add(new ModelSpec("rf", Balance.NONE, score));
        m.add(new ModelSpec("boost", Balance.NONE, score));
        m.add(new ModelSpec(J48, Balance.WEIGHT,
            new Variant(FeatureSet.PAPER, RenderDefaults.LABEL, 0.1, LabelRule.PAPER_LEVEL_SCALE, ModelTarget.CLASS)));
        return m;
    }

    /** The best of each kind: J48 on class labels and REPTree on the score, context features. */
    public static List<ModelSpec> quickMatrix(double levelScale, double classThreshold) {
        Variant cls = new Variant(RenderDefaults.FEATURES, RenderDefaults.LABEL, classThreshold, levelScale, ModelTarget.CLASS);
        Variant score = new Variant(RenderDefaults.FEATURES, RenderDefaults.LABEL, classThreshold, levelScale, ModelTarget.SCORE);
        return List.of(new ModelSpec(J48, Balance.WEIGHT, cls), new ModelSpec("reptree", Balance.NONE, score));
    }

    /**
     * The bench's J48: fixed parameters (leaves of at least 25 weighted instances) instead of the
     * trainer's cross-validated C/M grid, which cost a minute per model for no better curve.
     */
    static final String J48 = "j48 -C 0.25 -M 25";

    private final Config config;
    private final PrintStream log;
    private List<BenchRow> rows = List.of();

    public BenchRunner(Config config, PrintStream log) {
        config.validate();
        this.config = config;
        this.log = log;
    }

    /** The rows of the last {@link #run()}; empty before. */
    public List<BenchRow> rows() {
        return rows;
    }

    /** Runs everything and writes results.csv, speed-vs-error.png, heatmaps and README.md into the out folder. */
    public List<BenchRow> run() throws IOException {
        Files.createDirectories(config.out);
        Path work = config.out.resolve("work");
        Files.createDirectories(work);
        // Loaded once for its hash and shading cache; every render loads it again as its job says.
        LoadedScene scene = SceneLoader.load(config.scene);
        if ("box".equals(config.image.filter())) {
            log.println("warning: with the box filter Sunflow uses one grid sample per pixel, so every policy gives the"
                + " same image (see docs/architecture.md)");
        }
        Map<String, String> notes = new LinkedHashMap<>();
        FullDepthPass pass = FullDepthPass.render(config, scene, work, log, notes);
        Measure measure = new Measure(config, pass, log);
        Sweeps sweeps = new Sweeps(config, pass.store(), measure, log);
        rows = sweeps.rows();
        BenchRow contrast = sweeps.stock();
        Map<String, TrainingResult> trained = sweeps.train(work);
        sweeps.learned(trained, contrast);
        sweeps.oracle();
        new HeadToHead(config, measure, log).compare(rows, trained, contrast, notes);
        sweeps.checkContrastReplay(notes);
        BenchReport.write(config, rows, notes);
        return rows;
    }
}
