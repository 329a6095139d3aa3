package org.lass.learning;

import java.util.function.Consumer;
import org.lass.features.FeatureSchema;
import org.lass.features.LabelRule;
import org.lass.model.ModelFile;
import org.lass.model.ModelInfo;
import org.lass.model.ModelTarget;
import org.lass.model.RefineClassifier;
import org.lass.sampling.BucketObserver;
import org.lass.sampling.LearnedPolicy;
import org.lass.sampling.Policies;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.SamplerSettings;
import org.lass.sampling.WavePolicy;
import org.lass.training.Balance;
import org.lass.training.InstanceSample;
import org.lass.training.RenderDefaults;
import org.lass.training.Trainer;

/**
 * The learning of a render that learns inside itself ({@code render --learn}, {@code preview
 * --learn}, the driver of {@code lass spark --learn}): the full-depth patches' nodes go into a
 * bounded in-memory sample and their grids into a {@link QualityMatch}; between the phases it
 * trains with fixed parameters, compiles the model, matches its cutoff to Sunflow's contrast rule
 * (unless a cutoff is fixed) and returns the adaptive buckets' policy: the model's, or the rule's
 * when the model is not cheaper at the rule's quality. One place, so the window and the command
 * line cannot drift apart. The patches are routed by {@link PatchRouting}; a render to a quality
 * renders its waves with a {@link QualityAim}.
 */
public final class InRenderLearning implements Learner {
    /**
     * What the learning is asked to do.
     *
     * @param quality a PSNR the rest of the image must meet ({@code --quality}), or null to match
     *     Sunflow's rule at the render's own threshold
     */
    public record Plan(ModelInfo info, LabelRule rule, String classifier, Balance balance, int maxInstances, long seed,
                       boolean compiled, Double fixedCutoff, double defaultCutoff, int patches, int threads,
                       Double quality) {
    }

    private final Plan plan;
    private final InstanceSample sample;
    private final TrainingObserver nodes;
    private final QualityMatch match;
    private final PatchRouting routing;
    private final boolean heldOut;
    /** The model of a match without training, or null. */
    private final ModelFile given;
    private final RefineClassifier givenBackend;
    private final Consumer<String> phases;
    private final double spread;
    private volatile double slack = 1;
    private volatile Trainer.FixedTraining training;
    private volatile ModelFile model;
    private volatile RefineClassifier backend;
    private volatile QualityMatch.Match quality;
    private volatile QualityTarget.Choice target;
    private volatile QualityAim aim;
    private volatile boolean ruleFallback;
    private volatile double cutoff;
    private long compileNanos;
    private long matchNanos;
    private int matchedBuckets;
    private volatile boolean uninformative;
    /** Whether the match's patches outlive the render, for an animation's later frames ({@link #keepPatches}). */
    private volatile boolean keepPatches;
    /** The model as a render to a quality searched it, or null. */
    private volatile LearnedModel aimedModel;
    /** The model of the first patches, when it could not win ({@link #cannotWin}); else null. */
    private volatile EarlyCheck.Early early;
    /** What the match's bound cost the model of the first patches; null before the early check. */
    private volatile PatchAim aimCost;
    /**
     * A store hit's cutoff, to be confirmed on the probe's patches instead of matched on all of them
     * ({@link #confirmStoredCutoff}); NaN otherwise.
     */
    private volatile double storedCutoff = Double.NaN;
    /** What the probe's patches showed of {@link #storedCutoff}, or null (no check ran). */
    private volatile StoredCutoff.Check storedCheck;

    /**
     * @param plan the model's metadata (feature set, label, threshold, level scale, target, depths,
     *     scene), the trainer's settings and the buckets
     * @param phases told what the learning is doing, for a status line (may ignore it)
     */
    public InRenderLearning(Plan plan, Consumer<String> phases) {
        this.plan = plan;
        this.phases = phases;
        this.given = null;
        this.givenBackend = null;
        ModelInfo info = plan.info();
        boolean score = info.labels().target() == ModelTarget.SCORE;
        sample = new InstanceSample(plan.maxInstances(), plan.seed(), score, info.labels().threshold(),
            info.labels().levelScale());
        nodes = new TrainingObserver(FeatureSchema.of(info.labels().featureSet()), plan.rule(), sample::accept);
        int n = plan.patches();
        // A model does better on the patches it was trained on than elsewhere: with two or more,
        // even patches train and odd ones set the cutoff, so the match measures it out of sample.
        heldOut = plan.fixedCutoff() == null && n >= 2;
        match = plan.fixedCutoff() == null ? new QualityMatch(heldOut ? n / 2 : n, Math.max(1, n), plan.threads())
            : null;
        routing = match == null ? PatchRouting.toNodes(nodes)
            : heldOut ? PatchRouting.alternating(nodes, match) : PatchRouting.toBoth(nodes, match);
        spread = score ? 0 : RenderDefaults.CUTOFF_SPREAD;
        cutoff = plan.fixedCutoff() != null ? plan.fixedCutoff() : plan.defaultCutoff();
    }

    /**
     * A match without training ({@code --adaptive MODEL --match}): every full-depth patch is a
     * match bucket (the model has seen none of them) and {@link #learn} only sets the cutoff of
     * {@code given}. A probability model without a spread gets the default one.
     */
    public InRenderLearning(Plan plan, ModelFile given, RefineClassifier queried, Consumer<String> phases) {
        this.plan = plan;
        this.phases = phases;
        this.given = given;
        this.givenBackend = queried;
        sample = null;
        nodes = null;
        heldOut = true;
        match = new QualityMatch(plan.patches(), Math.max(1, plan.patches()), plan.threads());
        routing = PatchRouting.toMatch(match);
        spread = queried.predictsScore() ? 0 : given.labels().cutoffSpread() > 0 ? given.labels().cutoffSpread()
            : RenderDefaults.CUTOFF_SPREAD;
        cutoff = plan.defaultCutoff();
    }

    /**
     * The error the buckets may have over the rule's on the match patches: the patches' pixels end
     * at full depth (no error), so the rest of the image may take the whole image's share of it.
     */
    private void setSlack(SamplerSettings settings) {
        double image = (double) settings.imageWidth * settings.imageHeight;
        slack = image / Math.max(1, image - routing.pixels());
    }

    /**
     * Keeps the match's patches after the render (the waves search a copy that shares them): an
     * animation's later frames predict their error from them ({@link FrameCarry}) instead of tracing
     * their own.
     */
    public void keepPatches() {
        keepPatches = true;
    }

    /**
     * A match of a stored model ({@code render --store}, a hit) whose entry holds the cutoff its
     * learning render matched: the probe's patches check that cutoff ({@link StoredCutoff}), and
     * only when they show it misjudges this image are the other patches traced and the cutoff
     * matched on them. For a match to the rule only (not to a quality, not with a share the user
     * gave: that is traced whole).
     */
    public void confirmStoredCutoff(double cutoff) {
        if (given == null || plan.quality() != null) {
            throw new IllegalStateException("only a match of a given model to the rule confirms a stored cutoff");
        }
        storedCutoff = cutoff;
    }

    /**
     * After the probe: a stored cutoff ({@link #confirmStoredCutoff}) that the probe's patches
     * confirm settles the learning, and {@link #learn} renders the buckets at it without a match.
     */
    @Override
    public boolean settlesOnProbe() {
        return !Double.isNaN(storedCutoff) && given != null;
    }

    @Override
    public boolean settledByProbe(SamplerSettings settings) {
        if (!settlesOnProbe()) {
            return false;
        }
        phases.accept("checking the stored model's cutoff on the probe's full-depth patches");
        storedCheck = StoredCutoff.check(match, givenModel(), storedCutoff, Policies.factory("contrast", plan.rule()),
            settings);
        return storedCheck.kept();
    }

    /** The given model as the match replays it. */
    private LearnedModel givenModel() {
        return new LearnedModel(given.schema(), givenBackend, given.labels().levelScale(), spread,
            given.labels().threshold() == null ? plan.info().labels().threshold() : given.labels().threshold());
    }

    /** What the full-depth patches report to: the node sample and the quality match. */
    public BucketObserver observer() {
        return routing;
    }

    /**
     * Learns (or matches) and returns the buckets' policy; the match patches' grids are dropped
     * then, unless the waves of a quality target search them again (they drop them after the last).
     */
    @Override
    public PolicyFactory learn(SamplerSettings settings) throws Exception {
        PolicyFactory chosen = choose(settings);
        if (match != null && aim == null && !keepPatches) {
            match.clear();
        }
        return chosen;
    }

    /**
     * After a share of the patches: a model of those, matched on the held-out ones so far at the
     * point estimate (not the bound: few patches make a bound wide), that reaches the rule's error
     * at no cutoff, or only with {@link EarlyCheck#EARLY_LOSS} times its samples, cannot win, and {@link
     * #learn} then hands the buckets to the rule without training again. Only for a render that
     * trains and matches the rule.
     */
    @Override
    public boolean cannotWin(SamplerSettings settings) throws Exception {
        if (given != null || match == null || !heldOut || plan.quality() != null) {
            return false;
        }
        setSlack(settings);
        phases.accept("checking a model of the full-depth patches so far against Sunflow's rule");
        EarlyCheck.Result r = EarlyCheck.run(sample, plan.classifier(), plan.balance(), plan.info(), plan.rule(), match,
            spread, slack, settings);
        if (r.matched()) {
            matchNanos = r.matchNanos();
        }
        early = r.early();
        if (!r.lost() && r.aim() != null) {
            aimCost = r.aim();
        }
        return r.lost();
    }

    /**
     * The patches in all at which the match's bound and the patches cost least together, from what
     * the bound cost at the early check ({@link PatchAim}); 0 before that check, or when it had no
     * figure (the rule made no error on the held-out patches).
     */
    @Override
    public int aimPatches(SamplerSettings settings, LearnBudget.Estimate budget) {
        PatchAim a = aimCost;
        return a == null ? 0 : a.patches(budget);
    }

    private PolicyFactory choose(SamplerSettings settings) throws Exception {
        setSlack(settings);
        if (given != null) {
            return matchGiven(settings);
        }
        if (early != null) {
            // The first patches' model could not reach the rule: the rule renders, nothing is trained again.
            training = early.training();
            backend = early.backend();
            model = withCutoff(early.training().model(), early.match().cutoff());
            quality = early.match();
            matchedBuckets = match.buckets();
            cutoff = early.match().cutoff();
            ruleFallback = true;
            return Policies.factory("contrast", plan.rule());
        }
        ModelInfo info = plan.info();
        phases.accept("training on " + sample.offered() + " nodes of the even full-depth patches");
        Trainer.FixedTraining trained = Trainer.trainFixed(sample, plan.classifier(), plan.balance(), info);
        ModelFile file = trained.model();
        long compileStart = System.nanoTime();
        RefineClassifier queried = file.backend(plan.compiled());
        compileNanos = System.nanoTime() - compileStart;
        if (plan.quality() != null && match != null) {
            phases.accept("choosing the policy that meets " + plan.quality() + " dB on the held-out full-depth patches");
            long matchStart = System.nanoTime();
            aimed(settings, trained.constant() ? null : new LearnedModel(file.schema(), queried,
                file.labels().levelScale(), spread, info.labels().threshold()), matchStart);
        } else if (match != null && !trained.constant()) {
            phases.accept("matching the cutoff to Sunflow's contrast rule on the full-depth patches");
            long matchStart = System.nanoTime();
            quality = match.match(Policies.factory("contrast", plan.rule()), new LearnedModel(file.schema(),
                queried, file.labels().levelScale(), spread, info.labels().threshold()), slack, RenderDefaults.MATCH_CONFIDENCE,
                settings);
            matched(matchStart, cutoff);
        }
        if (!trained.constant()) {
            file = withCutoff(file,
                info.labels().target() == ModelTarget.CLASS || quality != null || target != null ? cutoff : null);
        }
        model = file;
        backend = queried;
        training = trained;
        if (target != null) {
            return target.policy(LearnedPolicy.factory(file.schema(), queried, cutoff, file.labels().levelScale(), spread));
        }
        if (ruleFallback) {
            // The model matches the rule at no cutoff, or only with more samples: the rule is the cheaper one.
            return Policies.factory("contrast", plan.rule());
        }
        return LearnedPolicy.factory(file.schema(), queried, cutoff, file.labels().levelScale(), spread);
    }

    private PolicyFactory matchGiven(SamplerSettings settings) {
        if (plan.quality() != null) {
            phases.accept("choosing the policy that meets " + plan.quality() + " dB on the full-depth patches");
            aimed(settings, new LearnedModel(given.schema(), givenBackend, given.labels().levelScale(), spread,
                given.labels().threshold() == null ? plan.info().labels().threshold() : given.labels().threshold()), System.nanoTime());
            backend = givenBackend;
            model = withCutoff(given, cutoff);
            return target.policy(LearnedPolicy.factory(given.schema(), givenBackend, cutoff, given.labels().levelScale(),
                spread));
        }
        if (storedCheck != null && storedCheck.kept()) {
            // The probe's patches confirmed the stored cutoff: no match, the buckets render at it.
            backend = givenBackend;
            cutoff = storedCutoff;
            model = withCutoff(given, cutoff);
            return LearnedPolicy.factory(given.schema(), givenBackend, cutoff, given.labels().levelScale(), spread);
        }
        phases.accept("matching the model's cutoff to Sunflow's contrast rule on the full-depth patches");
        long matchStart = System.nanoTime();
        quality = match.match(Policies.factory("contrast", plan.rule()), givenModel(), slack,
            RenderDefaults.MATCH_CONFIDENCE, settings);
        backend = givenBackend;
        matched(matchStart, given.labels().cutoff() != null ? given.labels().cutoff() : plan.defaultCutoff());
        model = withCutoff(given, cutoff);
        if (ruleFallback) {
            return Policies.factory("contrast", plan.rule());
        }
        return LearnedPolicy.factory(given.schema(), givenBackend, cutoff, given.labels().levelScale(), spread);
    }

    /**
     * Chooses, on the match patches, what renders the rest of the image at the plan's quality: the
     * model (null: none) at a cutoff, the rule at a contrast, or full depth.
     */
    private void aimed(SamplerSettings settings, LearnedModel learnedModel, long matchStart) {
        target = QualityTarget.choose(match, learnedModel, plan.quality(), 1 / slack, QualityTarget.CONFIDENCE, settings);
        if (target.kind() != WavePolicy.Kind.FULL) {
            aim = new QualityAim(keepPatches ? match.sharing() : match, plan.quality(), target.kind() == WavePolicy.Kind.LEARNED ? learnedModel : null,
                target.family(), this::learnedPolicyAt, settings);
        }
        aimedModel = learnedModel;
        matchNanos = System.nanoTime() - matchStart;
        matchedBuckets = match.buckets();
        if (target.kind() == WavePolicy.Kind.LEARNED) {
            cutoff = target.setting();
        }
        ruleFallback = target.kind() == WavePolicy.Kind.RULE;
    }

    /** {@code file} with the cutoff (null: none) and the spread it renders with, as a saved model keeps them. */
    private ModelFile withCutoff(ModelFile file, Double cutoff) {
        return ModelFile.of(file.classifier(), file.header(), file.info().toBuilder().cutoff(cutoff)
            .cutoffSpread(spread > 0 ? spread : null).build());
    }

    /** The model's policy at {@code cutoff}, for a wave that takes the model (read when the wave starts). */
    private PolicyFactory learnedPolicyAt(double cutoff) {
        return LearnedPolicy.factory(model.schema(), backend, cutoff, model.labels().levelScale(), spread);
    }

    /** Takes the match's result, or keeps {@code otherwise} when the rule made no error on the match buckets. */
    private void matched(long matchStart, double otherwise) {
        matchNanos = System.nanoTime() - matchStart;
        matchedBuckets = match.buckets();
        if (quality.reference().squaredError() > 0) {
            cutoff = quality.cutoff();
            ruleFallback = quality.referenceIsCheaper();
        } else {
            // The rule makes no error on these buckets (flat ones): they say nothing of the cutoff.
            uninformative = true;
            quality = null;
            cutoff = otherwise;
        }
    }

    /** What the learning has produced so far, as one snapshot. */
    public LearningOutcome outcome() {
        return new LearningOutcome(training, model, backend, quality, target, ruleFallback, cutoff, slack,
            matchedBuckets, uninformative, early != null,
            early != null ? EarlyCheck.EARLY_CONFIDENCE : RenderDefaults.MATCH_CONFIDENCE, heldOut, compileNanos,
            matchNanos, keepPatches ? match : null, aimedModel, storedCheck);
    }

    /** The wave control of a render to a quality, or null. */
    @Override
    public WaveControl waves() {
        return aim;
    }

    /** What the waves of a render to a quality chose, in order, or null. */
    public String waveLog() {
        return aim == null ? null : aim.log();
    }

    /**
     * Whether every wave of a render to a quality took its family's cheapest setting (the image is
     * past the target at the least the family traces), or null when it rendered no waves.
     */
    public Boolean wavesAtCheapest() {
        return aim == null ? null : aim.cheapest();
    }
}
