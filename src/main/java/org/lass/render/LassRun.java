package org.lass.render;

import org.lass.training.ClassifierSpec;
import org.lass.training.LoadedData;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.lass.io.AtomicFile;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.lass.io.JsonText;
import org.lass.metrics.ErrorMetrics;
import org.lass.metrics.ErrorReport;
import org.lass.metrics.Heatmap;
import org.lass.metrics.ImageBuffer;
import org.lass.metrics.ImageIo;
import org.lass.model.ModelFile;
import org.lass.model.ModelInfo;
import org.lass.model.ModelTarget;
import org.lass.model.RefineClassifier;
import org.lass.sampling.FullPolicy;
import org.lass.sampling.LassSampler;
import org.lass.sampling.LearnBudget;
import org.lass.sampling.LearnPatches;
import org.lass.sampling.LearnPlan;
import org.lass.sampling.LearnedPolicy;
import org.lass.sampling.PhaseStats;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.Policies;
import org.lass.sampling.QualityMatch;
import org.lass.sampling.RenderCounters;
import org.lass.sampling.RenderSession;
import org.lass.sampling.SamplerSettings;
import org.lass.sampling.TrainingObserver;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.RenderStats;
import org.lass.scene.SceneSettings;
import org.lass.training.ArffStreamWriter;
import org.lass.training.Balance;
import org.lass.training.InRenderLearning;
import org.lass.training.RenderDefaults;
import org.lass.training.Trainer;
import org.lass.training.TrainerOptions;
import org.lass.training.TrainingResult;

/**
 * The lass part of one {@code lass render}: checks the job's lass values, sets up the render session (policy,
 * training writer, model), and after the render trains, writes the heatmap and compares with the
 * reference. Flags are checked before anything is rendered, so a bad one costs nothing.
 */
final class LassRun {
    /** {@code --learn}'s defaults (shared with {@code preview --learn}). */
    private final RenderJob job;
    private final Outputs out;
    private final LabelSettings labels;
    private final TrainingSettings training;
    /** The policy's parts, null (or false) where the policy has none. */
    private final Policies builtIn;
    private final Path trainModel;
    private final Path givenModel;
    private final boolean learnMode;
    private final boolean match;
    private final Double givenCutoff;
    private final Double givenShare;
    private final Backend backendChoice;
    private RenderSession session;
    private ArffStreamWriter arffWriter;
    private TrainingObserver trainingObserver;
    private Path arffPath;
    private boolean temporaryArff;
    private ModelFile model;
    private RefineClassifier backend;
    private FeatureSet featureSet;
    private LabelKind label;
    private double threshold;
    private LabelRule rule;
    private double cutoff;
    private TrainerOptions trainerOptions;
    private ModelTarget target = ModelTarget.CLASS;
    private SceneSettings settings;
    /** The sample grid the sampler will lay out, read from the same options (set in {@link #prepare}). */
    private SamplerSettings grid;
    /** An oracle render of a scene whose irradiance cache makes the look-ahead order matter. */
    private boolean inexactOracle;
    private ImageBuffer referenceImage;
    private double learnShare;
    /** {@code --adaptive --match}: the first phase only sets the cutoff. */
    private boolean matchOnly;
    private int learnPatches;
    private int framesServed = 1;
    private InRenderLearning learning;
    private Trainer.FixedTraining learned;
    private QualityMatch.Match quality;
    private boolean ruleFallback;

    /** A model from an earlier frame ({@code -anim} with {@code --learn}), rendered with instead of learning. */
    private ModelFile reused;
    private RefineClassifier reusedBackend;
    private int reusedFrom;

    LassRun(RenderJob job) {
        this.job = job;
        this.out = job.outputs();
        this.labels = job.labels();
        this.training = job.training();
        PolicyChoice p = job.policy();
        builtIn = p instanceof PolicyChoice.BuiltIn b ? b.policy() : null;
        trainModel = p instanceof PolicyChoice.Train t ? t.model() : null;
        givenModel = p instanceof PolicyChoice.Learned l ? l.model() : p instanceof PolicyChoice.Match m ? m.model() : null;
        learnMode = p instanceof PolicyChoice.Learn;
        match = p instanceof PolicyChoice.Match;
        givenCutoff = p instanceof PolicyChoice.Learned l ? l.cutoff() : p instanceof PolicyChoice.Train t ? t.cutoff()
            : p instanceof PolicyChoice.Learn l ? l.cutoff() : null;
        givenShare = p instanceof PolicyChoice.Learn l ? l.share() : p instanceof PolicyChoice.Match m ? m.share() : null;
        Backend b = p instanceof PolicyChoice.Learned l ? l.backend() : p instanceof PolicyChoice.Match m ? m.backend()
            : p instanceof PolicyChoice.Learn l ? l.backend() : null;
        backendChoice = b == null ? Backend.AUTO : b;
    }

    /** The frames a model this run learns will render: an animation's first frame learns for all of them. */
    LassRun servingFrames(int frames) {
        this.framesServed = frames;
        return this;
    }

    /**
     * A run for a later frame of {@code -anim}: with {@code --learn} and the model the first frame
     * learned, it renders with that model as {@code --adaptive} would; otherwise as {@code job} says.
     */
    static LassRun reusing(RenderJob job, LassRun first, int fromFrame) {
        LassRun run = new LassRun(job);
        if (run.learnMode && first.learned != null) {
            run.reused = first.model;
            run.reusedBackend = first.backend;
            run.reusedFrom = fromFrame;
        }
        return run;
    }

    /** Checks the job's values on their own, before the scene is loaded (the command line's messages). */
    void validate() {
        if (match && givenModel == null) {
            throw new UsageException("--match needs --adaptive MODEL (--learn matches its own model)");
        }
        if (match && givenCutoff != null) {
            throw new UsageException("--match sets the cutoff: give --match or --cutoff, not both");
        }
        if (!learnMode && !match && givenShare != null) {
            throw new UsageException("--learn-share needs --learn or --adaptive MODEL --match");
        }
        if (!learnMode && !match && out.savedModel() != null) {
            throw new UsageException("--save-model needs --learn or --adaptive MODEL --match (--train writes its model"
                + " itself)");
        }
        if (givenShare != null && !(givenShare > 0 && givenShare < 1)) {
            throw new UsageException("--learn-share must be in (0, 1), got " + givenShare);
        }
        learnShare = givenShare == null ? LearnPatches.DEFAULT_SHARE : givenShare;
        if (job.usesLassSampler() && job.image().sampler() != null && !LassSampler.NAME.equals(job.image().sampler())) {
            throw new UsageException("-sampler " + job.image().sampler() + " conflicts with lass's flags, which use the "
                + LassSampler.NAME + " sampler");
        }
        label = labels.label() == null ? LabelKind.MEAN : labels.label();
        threshold = labels.threshold() != null ? labels.threshold() : learnMode ? RenderDefaults.LEARN_THRESHOLD
            : RenderDefaults.THRESHOLD;
        if (!(threshold >= 0) || Double.isInfinite(threshold)) {
            throw new UsageException("--threshold must be a finite number >= 0, got " + labels.threshold());
        }
        double scale = labels.levelScale() == null ? LabelRule.DEFAULT_LEVEL_SCALE : labels.levelScale();
        rule = Checks.parse(() -> new LabelRule(label, threshold, scale));
        featureSet = training.features();
        if (givenCutoff != null && !(givenCutoff >= 0 && givenCutoff < Double.POSITIVE_INFINITY)) {
            throw new UsageException("--cutoff must be a finite number >= 0, got " + givenCutoff);
        }
        if (givenCutoff != null && givenModel == null && trainModel == null && !learnMode) {
            throw new UsageException("--cutoff needs --adaptive MODEL or --learn (or --train, for the report's headline"
                + " figures)");
        }
        if (givenCutoff != null && trainModel != null && givenCutoff > 1) {
            throw new UsageException("--cutoff must be in [0, 1] with --train, got " + givenCutoff);
        }
        cutoff = givenCutoff != null ? givenCutoff : learnMode ? RenderDefaults.LEARN_CUTOFF : RenderDefaults.CUTOFF;
        if (out.heatmap() != null) {
            Checks.requirePngTarget(out.heatmap(), "--heatmap");
        }
        if (out.reference() != null && !Files.isRegularFile(out.reference())) {
            throw new UsageException("reference image not found: " + out.reference());
        }
        TrainingSettings t = training;
        if (trainModel != null) {
            Checks.requireWritableTarget(trainModel, "--train");
            if (out.arff() != null) {
                Checks.requireWritableTarget(out.arff(), "--arff");
            }
            target = t.target() == null ? ModelTarget.CLASS : t.target();
            trainerOptions = Checks.trainerOptions(t.classifier() != null ? t.classifier() : RenderDefaults.TRAIN_CLASSIFIER,
                t.folds(), t.seed(), t.maxInstances() == null ? RenderDefaults.TRAIN_MAX_INSTANCES : t.maxInstances(),
                t.balance(), t.selectJ48(), cutoff, target);
        } else if (learnMode) {
            target = t.target() == null ? ModelTarget.CLASS : t.target();
            if (target == ModelTarget.CLASS && cutoff > 1) {
                throw new UsageException("--cutoff must be in [0, 1] for a model of P(refine), got " + cutoff);
            }
            if (target == ModelTarget.SCORE && givenCutoff == null) {
                cutoff = threshold;
            }
            // Checks classifier, balance and instance limit as training would; the cutoff here is the report's only.
            trainerOptions = Checks.trainerOptions(t.classifier() != null ? t.classifier() : RenderDefaults.LEARN_CLASSIFIER,
                t.folds(), t.seed(), t.maxInstances() == null ? RenderDefaults.LEARN_MAX_INSTANCES : t.maxInstances(),
                t.balance(), false, RenderDefaults.CUTOFF, target);
            featureSet = featureSet == null ? FeatureSet.CONTEXT : featureSet;
            if (out.savedModel() != null) {
                Checks.requireWritableTarget(out.savedModel(), "--save-model");
            }
        } else if (t.target() != null) {
            throw new UsageException("--target is a training option: use it with --train or --learn");
        }
        if (givenModel != null && !Files.isRegularFile(givenModel)) {
            throw new UsageException("model file not found: " + givenModel);
        }
        if (match && out.savedModel() != null) {
            Checks.requireWritableTarget(out.savedModel(), "--save-model");
        }
    }

    /** Bytes of one instance row held in memory: Weka's dense instance (values, weight, object headers). */
    static final int ROW_OVERHEAD_BYTES = 64;

    /**
     * Adds what lass's flags hold beside the image and the grids: the heatmap, the reference image,
     * and for training the buckets' instance rows waiting for their turn and the instances the trainer
     * keeps (at most twice {@code --max-instances}, each with the copies cross-validation makes).
     */
    void addTo(org.lass.scene.RenderBudget budget) {
        long pixels = budget.pixels();
        if (out.heatmap() != null && active()) {
            int scale = Math.max(1, Math.min(8, 640 / Math.max(1, budget.settings().width())));
            budget.add("heatmap", pixels * (8 + 4L * scale * scale));
        }
        if (out.reference() != null) {
            budget.add("reference image", pixels * 36);
        }
        if (trainModel == null && !learnMode) {
            return;
        }
        FeatureSet fs = featureSet == null ? FeatureSet.CONTEXT : featureSet;
        long rowBytes = (FeatureSchema.of(fs).size() + 1) * 8L;
        double nodes = pixels * budget.nodesPerPixel();
        double bucketNodes = budget.bucketPixels() * budget.nodesPerPixel();
        // Rows of a bucket grow by doubling (up to twice their size); one per thread and as many waiting.
        budget.add("training rows of buckets", (long) (2 * budget.threads() * 2 * bucketNodes * rowBytes));
        long max = training.maxInstances() != null ? training.maxInstances() : learnMode ? RenderDefaults.LEARN_MAX_INSTANCES
            : RenderDefaults.TRAIN_MAX_INSTANCES;
        double kept = Math.min(2.0 * max, nodes);
        budget.add("training instances", (long) (2 * kept * (rowBytes + ROW_OVERHEAD_BYTES)));
    }

    /** The session of this render once prepared (null for Sunflow's own samplers). */
    RenderSession session() {
        return session;
    }

    ImageBuffer referenceImage() {
        return referenceImage;
    }

    /** Whether this render uses lass's sampler (and so a session). */
    boolean active() {
        return job.usesLassSampler();
    }

    /**
     * After the scene's own options and the user's overrides are applied: loads the model, opens the
     * training writer and registers the session; returns the options that select it.
     */
    RenderOptions prepare(LoadedScene scene, PrintStream err) throws IOException {
        settings = scene.settings();
        if (out.reference() != null) {
            // A reference of another size is refused from its header, before its pixels are decoded.
            int[] size = ImageIo.size(out.reference());
            if (size != null && (size[0] != settings.width() || size[1] != settings.height())) {
                throw new UsageException("reference " + out.reference() + " is " + size[0] + "x" + size[1]
                    + ", the render is " + settings.width() + "x" + settings.height());
            }
            referenceImage = ImageIo.readBuffer(out.reference());
            if (referenceImage.width() != settings.width() || referenceImage.height() != settings.height()) {
                throw new UsageException("reference " + out.reference() + " is " + referenceImage.width() + "x"
                    + referenceImage.height() + ", the render is " + settings.width() + "x" + settings.height());
            }
        }
        if (!active()) {
            return null;
        }
        // The grid as the sampler will read it (Sunflow's keys, defaults and clamping): the fit
        // check and the recorded depths use these values, not the scene's raw ones.
        grid = new SamplerSettings(SceneSettings.options(scene.api()), settings.width(), settings.height());
        if (trainModel != null) {
            if (grid.maxDepth <= 0 || grid.maxDepth <= grid.minDepth) {
                throw new UsageException("nothing to learn at -aa " + grid.minDepth + " " + grid.maxDepth
                    + ": training needs a finest depth D >= 1 above the coarsest, e.g. -aa 0 2");
            }
            FeatureSet fs = featureSet == null ? FeatureSet.CONTEXT : featureSet;
            featureSet = fs;
            FeatureSchema schema = FeatureSchema.of(fs);
            if (out.arff() != null) {
                arffPath = out.arff();
            } else {
                Path dir = trainModel.toAbsolutePath().getParent();
                arffPath = Files.createTempFile(dir, "." + trainModel.getFileName() + ".", ".arff.gz");
                Files.delete(arffPath);
                temporaryArff = true;
            }
            ModelInfo info = trainingInfo(scene);
            arffWriter = new ArffStreamWriter(arffPath, schema, info, target);
            trainingObserver = new TrainingObserver(schema, rule, arffWriter::write);
            session = new RenderSession("full (training)", s -> new FullPolicy()).addObserver(trainingObserver);
        } else if (reused != null) {
            model = reused;
            model.checkFits(grid.minDepth, grid.maxDepth, featureSet, null, null);
            backend = reusedBackend;
            if (givenCutoff != null) {
                session = new RenderSession("learned (model of frame " + reusedFrom + ")", Checks.parse(() ->
                    LearnedPolicy.factory(model.schema(), backend, cutoff, model.info().levelScale(),
                        model.info().cutoffSpread())));
            } else {
                // A cutoff does not carry its quality to another view: each frame matches its own on its patches.
                prepareMatch("learned (model of frame " + reusedFrom + "), cutoff matched in this frame");
            }
        } else if (learnMode) {
            prepareLearning(scene);
        } else if (givenModel != null) {
            model = ModelFile.load(givenModel);
            model.checkFits(grid.minDepth, grid.maxDepth, featureSet, labels.label() == null ? null : label,
                labels.threshold());
            boolean compiled = backendChoice != Backend.WEKA;
            try {
                backend = model.backend(compiled);
            } catch (RuntimeException e) {
                // A classifier whose structure does not fit its header (a damaged or hand-made file).
                throw new org.lass.model.ModelFileException("model file " + givenModel + " cannot be queried: "
                    + (e.getMessage() == null ? e.toString() : e.getMessage()));
            }
            if (backendChoice == Backend.COMPILED && !backend.describe().toLowerCase(Locale.ROOT).contains("compiled")
                && !backend.describe().toLowerCase(Locale.ROOT).contains("constant")) {
                throw new UsageException("--backend compiled needs a J48, REPTree, RandomForest or AdditiveRegression"
                    + " (over REPTrees) model; " + givenModel + " holds "
                    + model.info().classifierClass());
            }
            if (backend.predictsScore()) {
                cutoff = givenCutoff != null ? givenCutoff : model.info().cutoff() != null ? model.info().cutoff()
                    : model.info().threshold() != null ? model.info().threshold() : RenderDefaults.THRESHOLD;
            } else if (givenCutoff == null && model.info().cutoff() != null) {
                cutoff = model.info().cutoff();
            } else if (cutoff > 1) {
                throw new UsageException("--cutoff must be in [0, 1] for a model of P(refine), got " + cutoff);
            }
            double modelCutoff = cutoff;
            if (match) {
                prepareMatch("learned, cutoff matched in the render");
            } else {
                session = new RenderSession("learned", Checks.parse(() -> LearnedPolicy.factory(model.schema(), backend,
                    modelCutoff, model.info().levelScale(), model.info().cutoffSpread())));
            }
        } else {
            Policies policy = builtIn == null ? Policies.CONTRAST : builtIn;
            session = new RenderSession(policy.id(), policy.factory(rule));
            if (policy == Policies.ORACLE && scene.usesOrderDependentCache()) {
                inexactOracle = true;
                err.println("warning: " + scene.file() + " uses an order-dependent shading cache (irradiance cache):"
                    + " the oracle's full-depth look-ahead fills it in another order, so its image is not exact");
            }
        }
        session.register();
        LassSampler.register();
        return new RenderOptions().sampler(LassSampler.NAME).parameter(RenderSession.OPTION, session.id());
    }

    /**
     * {@code --learn}: the session renders the lattice's buckets at full depth into an in-memory
     * sample, trains with fixed parameters between the phases, and renders the rest with the model.
     */
    private void prepareLearning(LoadedScene scene) {
        choosePatches("--learn");
        ModelInfo info = trainingInfo(scene).toBuilder().cutoff(target == ModelTarget.CLASS ? cutoff : null).build();
        learning = new InRenderLearning(new InRenderLearning.Plan(info, rule, trainerOptions.classifier,
            trainerOptions.balance, trainerOptions.maxInstances, trainerOptions.seed, backendChoice != Backend.WEKA,
            givenCutoff, cutoff, learnPatches, settings.threads() > 0 ? settings.threads()
            : Runtime.getRuntime().availableProcessors()), phase -> { });
        session = new RenderSession("learned in the render", s -> new FullPolicy()).learnFirst(learningPlan());
    }

    /**
     * The full-depth patches of {@code --learn} or {@code --match}: the share given, or the default
     * count; usage errors for a grid without depth to refine.
     */
    private void choosePatches(String flag) {
        if (grid.maxDepth <= 0 || grid.maxDepth <= grid.minDepth) {
            throw new UsageException("nothing to learn at -aa " + grid.minDepth + " " + grid.maxDepth + ": " + flag
                + " needs a finest depth D >= 1 above the coarsest, e.g. -aa 0 2");
        }
        learnPatches = givenShare == null ? LearnPatches.defaultCount(settings.width(), settings.height())
            : LearnPatches.count(settings.width(), settings.height(), learnShare);
    }

    /**
     * {@code --adaptive MODEL --match}: a share of the buckets at full depth, the model's cutoff
     * matched on them to Sunflow's contrast rule (no training), the rest with the model.
     */
    private void prepareMatch(String policyName) {
        choosePatches("--match");
        matchOnly = true;
        ModelFile given = model;
        learning = new InRenderLearning(new InRenderLearning.Plan(given.info(), rule, null, null, 0, 0,
            backendChoice != Backend.WEKA, null, cutoff, learnPatches, settings.threads() > 0
            ? settings.threads() : Runtime.getRuntime().availableProcessors()), given, backend, phase -> { });
        session = new RenderSession(policyName, s -> new FullPolicy()).learnFirst(learningPlan());
    }

    /** The two phases over {@link #learning}: between them it learns (or matches), and this run takes its results. */
    private LearnPlan learningPlan() {
        return new LearnPlan(learnPatches, rule, !matchOnly, matchOnly ? 1 : framesServed, givenShare == null,
            learning.observer(), grid -> {
            PolicyFactory adaptive = learning.learn(grid);
            learned = learning.training();
            model = learning.model();
            backend = learning.backend();
            cutoff = learning.cutoff();
            quality = learning.quality();
            ruleFallback = learning.ruleFallback();
            return adaptive;
        });
    }

    private ModelInfo trainingInfo(LoadedScene scene) {
        return ModelInfo.builder().featureSet(featureSet).labelKind(label).aaDepths(grid.minDepth, grid.maxDepth)
            .threshold(threshold).levelScale(rule.levelScale()).target(target)
            .trainingScene(scene.file().toString(), scene.contentHash()).build();
    }

    /** The render failed or was cancelled: remove what was half-written. */
    void abort() {
        if (arffWriter != null) {
            arffWriter.abort();
        }
        if (session != null) {
            session.unregister();
        }
    }

    /**
     * After a successful render: trains, writes the heatmap and the model, compares with the
     * reference; returns what the render produced (the summary is formatted from it).
     */
    RenderResult finish(LoadedScene scene, CapturingDisplay display, RenderStats stats, PrintStream err)
        throws IOException {
        try {
            RenderResult.Session described = session == null ? null : describeSession();
            RenderResult.Reference reference = null;
            if (referenceImage != null) {
                ImageBuffer test = referenceImage.isLinear() ? display.toLinearImage() : display.toWrittenImage();
                ErrorReport error = ErrorMetrics.compare(test, referenceImage);
                reference = new RenderResult.Reference(out.reference().toString(), error);
            }
            String heatmap = null;
            if (out.heatmap() != null && session != null) {
                int max = 1 << (2 * Math.max(0, settings.aaMax()));
                Heatmap.of(session.samplesPerPixel(), settings.width(), settings.height(), "primary samples / pixel")
                    .withScale(Math.max(1, Math.min(8, 640 / Math.max(1, settings.width()))))
                    .withRange(0, Math.max(max, maxOf(session.samplesPerPixel())))
                    .writePng(out.heatmap());
                heatmap = out.heatmap().toString();
            }
            String savedModel = null;
            String trainingReport = null;
            String arff = null;
            if ((learned != null || (matchOnly && reused == null)) && out.savedModel() != null) {
                model = model.save(out.savedModel());
                savedModel = out.savedModel().toString();
            }
            if (arffWriter != null) {
                arffWriter.close();
                arffWriter = null;
                described = withDump(described, new RenderResult.TrainingDump(trainingObserver.instances(),
                    trainingObserver.positives(), trainingObserver.nonFiniteCorners()));
                try {
                    TrainingResult result = Trainer.trainFromArff(arffPath, trainModel, trainerOptions, null);
                    addDumpFigures(Path.of(result.report().reportPath()), stats);
                    err.print(result.report().toText());
                    err.printf(Locale.ROOT, "Dump           %d instances in %.1f s of full-depth rendering (%.0f instances/s)%n",
                        trainingObserver.instances(), stats.wallTimeSeconds(),
                        trainingObserver.instances() / Math.max(1e-9, stats.wallTimeSeconds()));
                    savedModel = trainModel.toString();
                    trainingReport = result.report().reportPath();
                    if (!temporaryArff) {
                        arff = arffPath.toString();
                    }
                } finally {
                    if (temporaryArff) {
                        Files.deleteIfExists(arffPath);
                    }
                }
            }
            SceneSettings s = stats.settings();
            return new RenderResult(null, scene.file().toString(), s.width(), s.height(), s.sampler(), s.aaMin(),
                s.aaMax(), s.filter(), new RenderResult.Samples(stats.primarySamplesPerPixel(), stats.eyeRays(),
                stats.shadowRays(), stats.reflectionRays(), stats.glossyRays(), stats.refractionRays(), stats.totalRays()),
                stats.wallTimeNanos(), described, reference, new RenderResult.Files(null, heatmap, savedModel,
                trainingReport, arff));
        } finally {
            if (session != null) {
                session.unregister();
            }
        }
    }

    private static RenderResult.Session withDump(RenderResult.Session s, RenderResult.TrainingDump dump) {
        return new RenderResult.Session(s.policy(), s.model(), s.cutoff(), s.oracleRule(), s.gridSamplesPerPixel(),
            s.learning(), s.levels(), s.minDepth(), s.maxDepth(), s.policyShare(), s.oracleLookAheadSamples(),
            s.inexactOracle(), s.nonFiniteSamples(), dump);
    }

    /** Adds the training render's figures (time to dump the instances) to the JSON report. */
    private void addDumpFigures(Path report, RenderStats stats) throws IOException {
        Map<String, Object> json = JsonText.readObject(Files.readString(report));
        Map<String, Object> dump = new LinkedHashMap<>();
        dump.put("scene", settingsText());
        dump.put("renderMillis", stats.wallTimeNanos() / 1_000_000);
        dump.put("instances", trainingObserver.instances());
        dump.put("refine", trainingObserver.positives());
        dump.put("instancesPerSecond", trainingObserver.instances() / Math.max(1e-9, stats.wallTimeSeconds()));
        dump.put("nonFiniteCorners", trainingObserver.nonFiniteCorners());
        long[] perLevel = trainingObserver.instancesPerLevel();
        Map<String, Object> levels = new LinkedHashMap<>();
        for (int level = 0; level < perLevel.length; level++) {
            if (perLevel[level] > 0) {
                levels.put(Integer.toString(level), perLevel[level]);
            }
        }
        dump.put("instancesPerLevel", levels);
        json.put("dump", dump);
        AtomicFile.writeString(report, JsonText.write(json) + "\n", "training report");
    }

    private String settingsText() {
        return settings.width() + "x" + settings.height() + ", aa " + settings.aaMin() + " " + settings.aaMax();
    }

    /** The session's figures: policy, grid samples, nodes per level and, when it learned, its phases. */
    private RenderResult.Session describeSession() {
        RenderCounters c = session.counters();
        SamplerSettings s = session.settings();
        LearnBudget.Estimate budget = session.budget();
        if (budget != null && budget.fallsBack()) {
            ruleFallback = true;
        }
        RenderResult.Learning learningFigures = null;
        if ((learnMode && reused == null) || matchOnly) {
            learningFigures = describeLearning(s);
        }
        java.util.List<RenderResult.Level> levels = new java.util.ArrayList<>();
        for (int i = 0; i < c.levels(); i++) {
            levels.add(new RenderResult.Level(c.topLevel + i, c.nodesRefined[i], c.nodesVisited[i]));
        }
        RenderResult.OracleRule oracle = session.policyName().equals("oracle")
            ? new RenderResult.OracleRule(label.id(), threshold, rule.levelScale()) : null;
        return new RenderResult.Session(session.policyName(), backend == null ? null : backend.describe(), cutoff, oracle,
            session.primarySamplesPerPixel(), learningFigures, levels, s.minDepth, s.maxDepth, session.policyShare(),
            c.fullDepthSamples, inexactOracle, c.nonFiniteSamples, null);
    }

    /** The split of a {@code --learn} render: full-depth patches, training, the buckets. */
    private RenderResult.Learning describeLearning(SamplerSettings s) {
        PhaseStats full = session.fullDepthPhase();
        PhaseStats adaptive = session.adaptivePhase();
        LearnBudget.Estimate budget = session.budget();
        double pixels = (double) s.imageWidth * s.imageHeight;
        RenderResult.Budget probe = budget == null ? null : new RenderResult.Budget(budget.probed(),
            budget.ruleSamples() / (double) Math.max(1, budget.fullSamples()),
            budget.oracleSamples() / (double) Math.max(1, budget.fullSamples()), budget.possibleSaving() / pixels,
            budget.costPerPatch(), budget.fixedCost(), budget.patches(), budget.given());
        RenderResult.Patches patches = full == null ? null : new RenderResult.Patches(full.buckets(), LearnPatches.SIDE,
            full.pixels() / pixels, full.seconds(), full.samplesPerPixel(s));
        RenderResult.Training training = null;
        if (learned != null) {
            LoadedData d = learned.data();
            training = new RenderResult.Training(session.learnNanos() / 1e9, learned.trainMillis() / 1e3,
                learning.compileNanos() / 1e9, classifierText(), d.data().numInstances(), d.totalNo() + d.totalYes(),
                d.totalYes(), learned.constant() ? learned.warnings().get(0) : null);
        }
        RenderResult.Match match = null;
        boolean uninformative = false;
        if (learned != null || matchOnly) {
            if (quality != null) {
                QualityMatch.Cost c = quality.cost();
                QualityMatch.Cost ref = quality.reference();
                match = new RenderResult.Match(quality.cutoff(), model.info().cutoffSpread(), learning.matchNanos() / 1e9,
                    quality.evaluated(), learning.heldOut(), c.squaredError(), ref.squaredError(), quality.reached(),
                    learning.slack(), RenderDefaults.MATCH_CONFIDENCE, c.samples() / (double) Math.max(1, ref.samples()));
            }
            uninformative = learning.uninformative();
        }
        RenderResult.Cost cost = budget == null || full == null ? null : new RenderResult.Cost(
            budget.costPerPatch() * full.buckets() / pixels, full.seconds(), session.learnNanos() / 1e9);
        RenderResult.Buckets buckets = adaptive == null ? null : new RenderResult.Buckets(adaptive.buckets(),
            adaptive.seconds(), adaptive.samplesPerPixel(s));
        RenderResult.Outcome outcome = budget != null && budget.fallsBack() ? RenderResult.Outcome.RULE_BY_PROBE
            : ruleFallback ? RenderResult.Outcome.RULE_BY_MATCH : RenderResult.Outcome.LEARNED;
        return new RenderResult.Learning(outcome, s.contrast, probe, patches, training, match, uninformative,
            learning.matchBuckets(), cost, buckets);
    }

    private String classifierText() {
        String options = model.info().classifierOptions();
        String name = model.info().classifierClass();
        name = name.substring(name.lastIndexOf('.') + 1);
        return options == null || options.isBlank() ? name : name + " " + options;
    }

    /** The learned (or re-matched) model with its cutoff, or null (before learning, or when it fell back at the probe). */
    ModelFile learnedModel() {
        return learning == null ? null : learning.model();
    }

    /** Whether a learning render's buckets render with Sunflow's rule: the probe or the match fell back. */
    boolean rendersWithRule() {
        return ruleFallback || (session.budget() != null && session.budget().fallsBack());
    }

    /** The patches a learning render asks for. */
    int learnPatches() {
        return learnPatches;
    }

    /** The cutoff the learned (or loaded) model refines at. */
    double cutoff() {
        return cutoff;
    }

    private static int maxOf(int[] values) {
        int m = 0;
        for (int v : values) {
            m = Math.max(m, v);
        }
        return m;
    }
}
