package org.lass.render;

import org.lass.training.LoadedData;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.lass.metrics.ErrorMetrics;
import org.lass.metrics.ErrorReport;
import org.lass.metrics.Heatmap;
import org.lass.metrics.ImageBuffer;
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
import org.lass.sampling.Learner;
import org.lass.sampling.QualityMatch;
import org.lass.sampling.QualityProbes;
import org.lass.sampling.QualityTarget;
import org.lass.sampling.WaveControl;
import org.lass.sampling.RenderCounters;
import org.lass.sampling.RenderSession;
import org.lass.sampling.SamplerSettings;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.RenderStats;
import org.lass.scene.SceneSettings;
import org.lass.training.InRenderLearning;
import org.lass.training.RenderDefaults;
import org.lass.training.Trainer;
import org.lass.training.TrainerOptions;

/**
 * The lass part of one frame of a {@link RenderJob}: checks the job's values ({@link JobValues})
 * before anything is rendered, so a bad one costs nothing; sets up the render session per mode
 * (built-in policy, training through {@link TrainingDump}, a given model through {@link GivenModel},
 * learning or matching in the render: {@code prepareLearning}, {@code prepareMatch},
 * {@code learningPlan}); after the render trains, writes the heatmap and the model, compares with
 * the reference and describes the session ({@code describeLearning}).
 */
final class LassRun {
    private final RenderJob job;
    /** The job's values, checked and with their defaults (set by {@link #validate}). */
    private JobValues v;
    private RenderSession session;
    /** A training render's instances and its training ({@code --train}). */
    private TrainingDump dump;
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
        if (job.policy() instanceof PolicyChoice.Learn && first.learned != null) {
            run.reused = first.model;
            run.reusedBackend = first.backend;
            run.reusedFrom = fromFrame;
        }
        return run;
    }

    /** Checks the job's values on their own, before the scene is loaded (the command line's messages). */
    void validate() {
        v = new JobValues(job);
        label = v.label;
        threshold = v.threshold;
        rule = v.rule;
        featureSet = v.featureSet;
        cutoff = v.cutoff;
        target = v.target;
        trainerOptions = v.trainerOptions;
        learnShare = v.learnShare;
    }

    /** Adds what the job holds beside the image and the grids to the memory estimate. */
    void addTo(org.lass.scene.RenderBudget budget) {
        v.addTo(budget);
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
        if (v.out.reference() != null) {
            referenceImage = GivenModel.reference(v.out.reference(), settings);
        }
        if (!active()) {
            return null;
        }
        // The grid as the sampler will read it (Sunflow's keys, defaults and clamping): the fit
        // check and the recorded depths use these values, not the scene's raw ones.
        grid = new SamplerSettings(SceneSettings.options(scene.api()), settings.width(), settings.height());
        if (v.trainModel != null) {
            if (grid.maxDepth <= 0 || grid.maxDepth <= grid.minDepth) {
                throw new UsageException("nothing to learn at -aa " + grid.minDepth + " " + grid.maxDepth
                    + ": training needs a finest depth D >= 1 above the coarsest, e.g. -aa 0 2");
            }
            FeatureSet fs = featureSet == null ? FeatureSet.CONTEXT : featureSet;
            featureSet = fs;
            dump = TrainingDump.open(v.trainModel, v.out.arff(), FeatureSchema.of(fs), trainingInfo(scene), target, rule);
            session = new RenderSession("full (training)", s -> new FullPolicy()).addObserver(dump.observer());
        } else if (reused != null) {
            model = reused;
            model.checkFits(grid.minDepth, grid.maxDepth, featureSet, null, null);
            backend = reusedBackend;
            if (v.givenCutoff != null) {
                session = new RenderSession("learned (model of frame " + reusedFrom + ")", Checks.parse(() ->
                    LearnedPolicy.factory(model.schema(), backend, cutoff, model.labels().levelScale(),
                        model.labels().cutoffSpread())));
            } else {
                // A cutoff does not carry its quality to another view: each frame matches its own on its patches.
                prepareMatch("learned (model of frame " + reusedFrom + "), cutoff matched in this frame");
            }
        } else if (v.learnMode) {
            prepareLearning(scene);
        } else if (v.givenModel != null) {
            GivenModel given = GivenModel.load(v, grid, featureSet, label, cutoff);
            model = given.model();
            backend = given.backend();
            cutoff = given.cutoff();
            double modelCutoff = cutoff;
            if (v.match) {
                prepareMatch("learned, cutoff matched in the render");
            } else {
                session = new RenderSession("learned", Checks.parse(() -> LearnedPolicy.factory(model.schema(), backend,
                    modelCutoff, model.labels().levelScale(), model.labels().cutoffSpread())));
            }
        } else {
            Policies policy = v.builtIn == null ? Policies.CONTRAST : v.builtIn;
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
            trainerOptions.balance, trainerOptions.maxInstances, trainerOptions.seed, v.backendChoice != Backend.WEKA,
            v.givenCutoff, cutoff, learnPatches, settings.threads() > 0 ? settings.threads()
            : Runtime.getRuntime().availableProcessors(), v.quality), phase -> { });
        session = probed(new RenderSession("learned in the render", s -> new FullPolicy()).learnFirst(learningPlan()));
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
        learnPatches = v.givenShare == null ? LearnPatches.defaultCount(settings.width(), settings.height())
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
            v.backendChoice != Backend.WEKA, null, cutoff, learnPatches, settings.threads() > 0
            ? settings.threads() : Runtime.getRuntime().availableProcessors(), v.quality), given, backend, phase -> { });
        session = probed(new RenderSession(policyName, s -> new FullPolicy()).learnFirst(learningPlan()));
    }

    /** A render to a PSNR measures its own error while it renders ({@link QualityProbes}). */
    private RenderSession probed(RenderSession s) {
        return v.quality == null ? s : s.probing(QualityProbes.forImage(grid));
    }

    /** The two phases over {@link #learning}: between them it learns (or matches), and this run takes its results. */
    private LearnPlan learningPlan() {
        return new LearnPlan(learnPatches, rule, !matchOnly, matchOnly ? 1 : framesServed,
            v.givenShare == null && v.quality == null, learning.observer(), new Learner() {
                @Override
                public PolicyFactory learn(SamplerSettings grid) throws Exception {
                    PolicyFactory adaptive = learning.learn(grid);
                    learned = learning.training();
                    model = learning.model();
                    backend = learning.backend();
                    cutoff = learning.cutoff();
                    quality = learning.quality();
                    ruleFallback = learning.ruleFallback();
                    return adaptive;
                }

                @Override
                public WaveControl waves() {
                    return learning.waves();
                }
            });
    }

    private ModelInfo trainingInfo(LoadedScene scene) {
        return ModelInfo.builder().featureSet(featureSet).labelKind(label).aaDepths(grid.minDepth, grid.maxDepth)
            .threshold(threshold).levelScale(rule.levelScale()).target(target)
            .trainingScene(scene.file().toString(), scene.contentHash()).build();
    }

    /** The render failed or was cancelled: remove what was half-written. */
    void abort() {
        if (dump != null) {
            dump.abort();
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
                reference = new RenderResult.Reference(v.out.reference().toString(), error);
            }
            String heatmap = null;
            if (v.out.heatmap() != null && session != null) {
                int max = 1 << (2 * Math.max(0, settings.aaMax()));
                Heatmap.of(session.samplesPerPixel(), settings.width(), settings.height(), "primary samples / pixel")
                    .withScale(Math.max(1, Math.min(8, 640 / Math.max(1, settings.width()))))
                    .withRange(0, Math.max(max, maxOf(session.samplesPerPixel())))
                    .writePng(v.out.heatmap());
                heatmap = v.out.heatmap().toString();
            }
            String savedModel = null;
            String trainingReport = null;
            String arff = null;
            if ((learned != null || (matchOnly && reused == null)) && v.out.savedModel() != null) {
                model = model.save(v.out.savedModel());
                savedModel = v.out.savedModel().toString();
            }
            if (dump != null) {
                described = withDump(described, dump.figures());
                TrainingDump.Trained trained = dump.train(trainerOptions, stats, settingsText(), err);
                dump = null;
                savedModel = trained.model();
                trainingReport = trained.report();
                arff = trained.arff();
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
        if ((v.learnMode && reused == null) || matchOnly) {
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
                learning.compileNanos() / 1e9, model.info().provenance().classifierText(), d.data().numInstances(), d.totalNo() + d.totalYes(),
                d.totalYes(), learned.constant() ? learned.warnings().get(0) : null);
        }
        RenderResult.Match match = null;
        boolean uninformative = false;
        if (learned != null || matchOnly) {
            if (quality != null) {
                QualityMatch.Cost c = quality.cost();
                QualityMatch.Cost ref = quality.reference();
                match = new RenderResult.Match(quality.cutoff(), model.labels().cutoffSpread(), learning.matchNanos() / 1e9,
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
            learning.matchBuckets(), cost, buckets, describeQuality());
    }

    /**
     * A render to a PSNR: what it chose, and what its probes measured of the whole image (on the driver
     * of {@code lass spark --quality}, the probes its tasks sent back); null otherwise.
     */
    RenderResult.Quality describeQuality() {
        QualityTarget.Choice c = learning.target();
        QualityProbes probes = session.probes();
        QualityProbes.Totals t = probes == null ? null : probes.totals();
        if (c == null || t == null || t.buckets() == 0) {
            return null;
        }
        QualityProbes.Estimate e = QualityProbes.estimate(t, QualityTarget.CONFIDENCE);
        String waves = learning.waveLog() == null ? "" : learning.waveLog().replace("contrast x",
            "contrast " + SummaryText.trimmed(session.settings().contrast) + " x");
        String policy = switch (c.kind()) {
            case LEARNED -> "the model";
            case RULE -> "Sunflow's rule";
            case FULL -> "full depth: neither the model nor the rule meets the target on the held-out patches";
        };
        return new RenderResult.Quality(c.target(), policy, waves, e.psnr(), e.lowerPsnr(), e.upperPsnr(), e.confidence(),
            t.drawn(), t.traced(), e.lowerPsnr() >= c.target(), Boolean.TRUE.equals(learning.wavesAtCheapest()));
    }

    /** The learned (or re-matched) model with its cutoff, or null (before learning, or when it fell back at the probe). */
    ModelFile learnedModel() {
        return learning == null ? null : learning.model();
    }

    /** Whether a learning render's buckets render with Sunflow's rule: the probe or the match fell back. */
    boolean rendersWithRule() {
        return ruleFallback || (session.budget() != null && session.budget().fallsBack());
    }

    /** The sample grid the sampler lays out (after {@link #prepare}). */
    SamplerSettings grid() {
        return grid;
    }

    /** The wave control of a render to a quality after its learning, or null (one policy for every bucket). */
    WaveControl waves() {
        return learning == null ? null : learning.waves();
    }

    /** What a render to a quality chose after its learning, or null. */
    QualityTarget.Choice qualityTarget() {
        return learning == null ? null : learning.target();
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
