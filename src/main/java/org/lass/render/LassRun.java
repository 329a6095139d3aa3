package org.lass.render;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.lass.image.ImageBuffer;
import org.lass.learning.FrameCarry;
import org.lass.learning.LearnPlan;
import org.lass.learning.QualityTarget;
import org.lass.learning.ReusedAim;
import org.lass.learning.WaveControl;
import org.lass.metrics.ErrorMetrics;
import org.lass.metrics.ErrorReport;
import org.lass.metrics.Heatmap;
import org.lass.model.ModelFile;
import org.lass.model.ModelInfo;
import org.lass.model.ModelTarget;
import org.lass.model.RefineClassifier;
import org.lass.sampling.FullPolicy;
import org.lass.sampling.LassSampler;
import org.lass.sampling.LearnedPolicy;
import org.lass.sampling.Policies;
import org.lass.sampling.QualityProbes;
import org.lass.sampling.RenderSession;
import org.lass.sampling.SamplerSettings;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.RenderStats;
import org.lass.scene.SceneSettings;
import org.lass.training.RenderDefaults;
import org.lass.training.TrainerOptions;

/**
 * The lass part of one frame of a {@link RenderJob}: checks the job's values ({@link JobValues})
 * before anything is rendered, so a bad one costs nothing; sets up the render session per mode
 * (built-in policy, training through {@link TrainingDump}, a given model through {@link GivenModel},
 * learning or matching in the render through {@link FrameLearning}); after the render trains,
 * writes the heatmap and the model, compares with the reference and hands the figures to
 * {@link FrameResult}.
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
    private int framesServed = 1;
    /** The frame's learning or matching in the render, or null. */
    private FrameLearning learning;

    /**
     * A model learned before, rendered with instead of learning: an earlier frame's ({@code -anim} with
     * {@code --learn}) or the model store's ({@code --store}, a hit).
     */
    private ModelFile reused;
    private RefineClassifier reusedBackend;
    /** Where {@link #reused} came from, for the policy's name ("model of frame 1", "stored model 3fa2..."). */
    private String reusedFrom;
    /** The model store ({@code --store}) and what this frame's key found there; null without a store or on later frames. */
    private ModelStore store;
    private StoreKey storeKey;
    private ModelStore.Lookup storeLookup;

    /** The frame this run renders ({@code -anim}; the scene's default frame otherwise). */
    private int frame;
    /**
     * What an earlier frame of {@code -anim} handed on, when this frame renders with it and traces no
     * full-depth patches; else null.
     */
    private FrameCarry carry;
    /** The waves of a frame rendering with {@link #carry} to a quality, or null. */
    private ReusedAim reusedAim;
    /** What this frame hands the next (set by {@link #finish}), or null. */
    private FrameCarry handOn;
    /**
     * The frame whose model this frame re-matched on patches of its own, because the frame before was
     * misjudged; 0 when it did not.
     */
    private int rematchedFrom;
    /** Whether this frame's probes show the carried patches misjudge it ({@link FrameCarry#misjudges}). */
    private boolean misjudged;
    /** The ratio of measured to predicted error this frame's waves ended with (NaN: none). */
    private double endRatio = Double.NaN;

    LassRun(RenderJob job) {
        this.job = job;
    }

    /** The frames a model this run learns will render: an animation's first frame learns for all of them. */
    LassRun servingFrames(int frames) {
        this.framesServed = frames;
        return this;
    }

    /** The frame this run renders. */
    LassRun atFrame(int number) {
        this.frame = number;
        return this;
    }

    /**
     * A run for frame {@code number}, a later frame of {@code -anim} after {@code previous}: with
     * {@code --learn} (or {@code --quality}) it renders with what an earlier frame learned and
     * traces no full-depth patches ({@link FrameCarry}: at that frame's cutoff, or to the quality
     * in waves its own probes aim); when the previous frame's probes showed the carried patches
     * misjudge it, it matches the model's cutoff on patches of its own instead, and hands those on.
     * Otherwise (the first frame learned nothing) it renders as {@code job} says.
     */
    static LassRun reusing(RenderJob job, LassRun previous, int number) {
        LassRun run = new LassRun(job).atFrame(number);
        FrameCarry carried = previous.handOn;
        if (!(job.policy() instanceof PolicyChoice.Learn) || carried == null) {
            return run;
        }
        if (previous.misjudged || carried.needsReferences()) {
            run.reused = carried.model();
            run.reusedBackend = carried.backend();
            run.reusedFrom = "model of frame " + carried.frame();
            run.rematchedFrom = carried.frame();
        } else {
            run.carry = carried;
        }
        return run;
    }

    /** Checks the job's values on their own, before the scene is loaded (the command line's messages). */
    void validate() {
        v = new JobValues(job);
        take(v);
    }

    /** The label, features, cutoff and trainer settings of {@code values} become this run's. */
    private void take(JobValues values) {
        label = values.label;
        threshold = values.threshold;
        rule = values.rule;
        featureSet = values.featureSet;
        cutoff = values.cutoff;
        target = values.target;
        trainerOptions = values.trainerOptions;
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
        if (reused == null && carry == null && v.store != null) {
            lookUpStore(scene, err);
        }
        if (v.trainModel != null) {
            if (grid.maxDepth <= 0 || grid.maxDepth <= grid.minDepth) {
                throw new UsageException("nothing to learn at -aa " + grid.minDepth + " " + grid.maxDepth
                    + ": training needs a finest depth D >= 1 above the coarsest, e.g. -aa 0 2");
            }
            FeatureSet fs = featureSet == null ? RenderDefaults.FEATURES : featureSet;
            featureSet = fs;
            dump = TrainingDump.open(v.trainModel, v.out.arff(), FeatureSchema.of(fs), trainingInfo(scene), target, rule);
            session = new RenderSession("full (training)", s -> new FullPolicy()).addObserver(dump.observer());
        } else if (carry != null) {
            prepareCarried();
        } else if (reused != null) {
            model = reused;
            model.checkFits(grid.minDepth, grid.maxDepth, featureSet, null, null);
            backend = reusedBackend;
            if (v.givenCutoff != null) {
                session = new RenderSession("learned (" + reusedFrom + ")", Checks.parse(() ->
                    LearnedPolicy.factory(model.schema(), backend, cutoff, model.labels().levelScale(),
                        model.labels().cutoffSpread())));
            } else {
                // A store hit pays its aim, not new references (its cutoff won its match); otherwise a cutoff does
                // not carry its quality to another view: each frame matches its own on its patches.
                prepareMatch(storeHit() && storeLookup.entry().modelWon() ? reused.labels().cutoff() : null,
                    "learned (" + reusedFrom + "), its stored cutoff unless this render's probe shows it misjudges"
                        + " the image",
                    "learned (" + reusedFrom + "), cutoff matched in this " + (storeHit() ? "render" : "frame"));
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
                // A model is paid for: the cutoff it was saved with is checked as a store hit's.
                prepareMatch(model.labels().cutoff(),
                    "learned, its saved cutoff unless this render's probe shows it misjudges the image",
                    "learned, cutoff matched in the render");
            } else {
                session = new RenderSession("learned", Checks.parse(() -> LearnedPolicy.factory(model.schema(), backend,
                    modelCutoff, model.labels().levelScale(), model.labels().cutoffSpread())));
            }
        } else {
            Policies policy = v.builtIn == null ? Policies.CONTRAST : v.builtIn;
            session = RenderSession.builtIn(policy, rule);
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
     * {@code --store}: looks the frame's key up. On a hit the stored model is this run's {@link #reused}
     * model and the render goes on as {@code --adaptive ENTRY --match} would (its label, features and
     * cutoff those of that job; {@code --adaptive ENTRY --cutoff C} with a cutoff, {@code --adaptive
     * ENTRY --quality DB} with a target): no training, no model learned, only the match's full-depth
     * patches traced; and without a share, cutoff or target, when the entry's learning rendered with
     * its model, only the probe's patches unless they show the stored cutoff misjudges this image
     * ({@code learning.StoredCutoff}). On a miss the render learns, and {@link #finish} writes the entry.
     */
    private void lookUpStore(LoadedScene scene, PrintStream err) {
        store = new ModelStore(v.store);
        storeKey = StoreKey.of(scene.set().hash(), grid, rule, featureSet, trainerOptions, target);
        storeLookup = store.find(storeKey, grid, featureSet, rule, v.backendChoice != Backend.WEKA, err);
        if (!storeLookup.hit()) {
            return;
        }
        ModelStore.Entry entry = storeLookup.entry();
        PolicyChoice same = v.givenCutoff != null ? new PolicyChoice.Learned(entry.file(), v.givenCutoff, v.backendChoice)
            : new PolicyChoice.Match(entry.file(), v.givenShare, v.backendChoice, v.quality);
        Outputs o = v.out;
        JobValues matching = new JobValues(job.withPolicy(same)
            .withOutputs(new Outputs(o.image(), o.heatmap(), o.reference(), null, null, null)));
        take(matching);
        reused = entry.model();
        reusedBackend = entry.backend();
        cutoff = GivenModel.cutoff(reused, reusedBackend, v.givenCutoff, matching.cutoff);
        reusedFrom = "stored model " + storeKey.hex().substring(0, 12);
    }

    /** Whether this frame renders with the model store's entry (a hit). */
    private boolean storeHit() {
        return storeLookup != null && storeLookup.hit();
    }

    /** {@code --learn}: the frame's learning plan ({@link FrameLearning}) and the session that learns first. */
    private void prepareLearning(LoadedScene scene) {
        int patches = FrameLearning.patches("--learn", v, grid, settings);
        ModelInfo info = trainingInfo(scene).toBuilder().cutoff(target == ModelTarget.CLASS ? cutoff : null).build();
        learning = FrameLearning.learn(v, settings, info, rule, trainerOptions, cutoff, patches, framesServed,
            this::tookLearning);
        if (framesServed > 1) {
            learning.keepPatchesForLaterFrames();
        }
        session = learning.session("learned in the render", grid);
    }

    /**
     * A later frame of {@code -anim} with what an earlier one learned: the model (or the rule) at that
     * frame's cutoff, or to the quality in waves its probes aim from that frame's patches; no patch.
     */
    private void prepareCarried() {
        model = carry.model();
        backend = carry.backend();
        cutoff = carry.cutoff();
        model.checkFits(grid.minDepth, grid.maxDepth, featureSet, null, null);
        String from = "frame " + carry.frame();
        String what = carry.ruleFallback() ? "Sunflow's contrast rule, as " + from + "'s match chose"
            : "learned (model of " + from + ")";
        if (v.quality == null) {
            session = new RenderSession(what + (carry.ruleFallback() ? "" : ", cutoff of " + from), carry.policy(rule));
        } else {
            reusedAim = carry.aim(grid);
            session = new RenderSession(what + ", aimed by this frame's probes", s -> new FullPolicy())
                .learnFirst(FrameCarry.waves(reusedAim)).probing(QualityProbes.forImage(grid));
        }
    }

    /**
     * A match of a model that comes with a cutoff worth trusting ({@code given}: a store hit's that won its
     * match, or the one a model was saved with; null for none): at the default share and without a quality,
     * the probe's patches check it and only when they show it misjudges this image is it matched on more
     * of them ({@code learning.StoredCutoff}); else the cutoff is matched on the patches. The session is
     * named {@code checked} or {@code matched} accordingly.
     */
    private void prepareMatch(Double given, String checked, String matched) {
        if (given != null && v.givenShare == null && v.quality == null) {
            prepareMatch(checked);
            learning.confirmStoredCutoff(given);
        } else {
            prepareMatch(matched);
        }
    }

    /** {@code --adaptive MODEL --match}: the model's cutoff matched on the patches ({@link FrameLearning}). */
    private void prepareMatch(String policyName) {
        int patches = FrameLearning.patches("--match", v, grid, settings);
        learning = FrameLearning.match(v, settings, model, backend, rule, cutoff, patches, framesServed,
            this::tookLearning);
        // Only -anim's --learn and --quality hand a frame's patches on; --adaptive MODEL matches every frame.
        if ((framesServed > 1 && job.policy() instanceof PolicyChoice.Learn) || rematchedFrom > 0) {
            learning.keepPatchesForLaterFrames();
        }
        session = learning.session(policyName, grid);
    }

    /** Between the phases: the model, back end and cutoff the learning produced are this run's. */
    private void tookLearning() {
        model = learning.model();
        backend = learning.backend();
        cutoff = learning.cutoff();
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
            handOver();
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
                    .withScale(HeatmapScale.forWidth(settings.width()))
                    .withRange(0, Math.max(max, maxOf(session.samplesPerPixel())))
                    .writePng(v.out.heatmap());
                heatmap = v.out.heatmap().toString();
            }
            String savedModel = null;
            String trainingReport = null;
            String arff = null;
            if (learning != null && (learning.learned() != null || (learning.matchOnly() && (reused == null || storeHit())))
                && v.out.savedModel() != null) {
                model = model.save(v.out.savedModel());
                savedModel = v.out.savedModel().toString();
            }
            if (storeKey != null) {
                described = FrameResult.withStored(described, stored(scene, described, err));
            }
            if (dump != null) {
                described = FrameResult.withDump(described, dump.figures());
                TrainingDump.Trained trained = dump.train(trainerOptions, stats, settingsText(), err);
                dump = null;
                savedModel = trained.model();
                trainingReport = trained.report();
                arff = trained.arff();
            }
            return FrameResult.of(scene, stats, described, reference, new RenderResult.Files(null, heatmap, savedModel,
                trainingReport, arff));
        } finally {
            if (session != null) {
                session.unregister();
            }
        }
    }

    /**
     * After the render: what this frame hands the next of {@code -anim} (what it learned or matched,
     * or what it was handed), and whether its probes show the carried patches misjudge it.
     */
    private void handOver() {
        if (learning != null && ((framesServed > 1 && job.policy() instanceof PolicyChoice.Learn) || rematchedFrom > 0)) {
            handOn = FrameCarry.of(frame, learning.inRender(), v.quality);
        } else {
            handOn = carry;
        }
        if (reusedAim != null && session.probes() != null) {
            QualityProbes.Totals totals = session.probes().totals();
            endRatio = reusedAim.finish(totals);
            misjudged = FrameCarry.misjudges(QualityProbes.estimate(totals, QualityTarget.CONFIDENCE), v.quality,
                reusedAim.cheapest(), endRatio);
        }
    }

    /** What the model store gave or took ({@link ModelStore#result}): the model is stored only when this frame learned one. */
    private RenderResult.Stored stored(LoadedScene scene, RenderResult.Session described, PrintStream err) {
        boolean learned = learning != null && learning.learned() != null && model != null;
        RenderResult.CutoffCheck check = learning == null ? null
            : FrameResult.cutoffCheck(learning.inRender().outcome().storedCheck());
        return store.result(storeKey, storeLookup, learned ? model : null, scene.file().toString(),
            scene.set().describe(), described == null ? null : described.learning(),
            (long) settings.width() * settings.height(), check, err);
    }

    private String settingsText() {
        return settings.width() + "x" + settings.height() + ", aa " + settings.aaMin() + " " + settings.aaMax();
    }

    /** The session's figures ({@link FrameResult}): with the learning's phases when this frame learned or matched. */
    private RenderResult.Session describeSession() {
        boolean learnedHere = (v.learnMode && reused == null && carry == null) || (learning != null && learning.matchOnly());
        RenderResult.Session s = FrameResult.session(session, learnedHere ? learning : null, backend, cutoff, label,
            threshold, rule, inexactOracle);
        if (carry != null) {
            return FrameResult.withLearning(s, FrameResult.carried(session, carry, reusedAim, endRatio, misjudged));
        }
        if (rematchedFrom > 0 && s.learning() != null) {
            return FrameResult.withLearning(s, FrameResult.rematched(s.learning(), rematchedFrom));
        }
        return s;
    }

    /**
     * A render to a PSNR: what it chose, and what its probes measured of the whole image (on the driver
     * of {@code lass spark --quality}, the probes its tasks sent back); null otherwise.
     */
    RenderResult.Quality describeQuality() {
        return learning == null ? null : FrameResult.quality(session, learning.inRender());
    }

    /**
     * The model store's entry when this frame renders with it at a given cutoff ({@code --learn --cutoff C
     * --store DIR}, a hit): nothing is learned or matched, the buckets render with it at {@link #cutoff};
     * else null. For the driver of {@code lass spark}, which ships it as it ships a learned model.
     */
    ModelFile storedModelAtGivenCutoff() {
        return storeHit() && learning == null ? model : null;
    }

    /**
     * On the driver of {@code lass spark}, once the image is written: what the model store gave or took,
     * as {@link #finish} gives it locally (a miss's learned model written to the store now, atomically);
     * null without a store. The driver's session rendered no bucket, but a miss's figures are the
     * learning's (its patches, training and match), which the driver traced as a local render does; a
     * hit's are the entry's (and a hit at a given cutoff has no session figures: it rendered nothing here).
     */
    RenderResult.Stored storeOnDriver(LoadedScene scene, PrintStream err) {
        return storeKey == null ? null : stored(scene, storeHit() ? null : describeSession(), err);
    }

    /** The learned (or re-matched) model with its cutoff, or null (before learning, or when it fell back at the probe). */
    ModelFile learnedModel() {
        return learning == null ? null : learning.inRender().outcome().model();
    }

    /** Whether a learning render's buckets render with Sunflow's rule: the probe or the match fell back. */
    boolean rendersWithRule() {
        return (learning != null && learning.ruleFallback())
            || (LearnPlan.budgetOf(session) != null && LearnPlan.budgetOf(session).fallsBack());
    }

    /** The sample grid the sampler lays out (after {@link #prepare}). */
    SamplerSettings grid() {
        return grid;
    }

    /** The wave control of a render to a quality after its learning, or null (one policy for every bucket). */
    WaveControl waves() {
        return learning == null ? null : learning.inRender().waves();
    }

    /** What a render to a quality chose after its learning, or null. */
    QualityTarget.Choice qualityTarget() {
        return learning == null ? null : learning.inRender().outcome().target();
    }

    /** The patches a learning render asks for. */
    int learnPatches() {
        return learning == null ? 0 : learning.patches();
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
