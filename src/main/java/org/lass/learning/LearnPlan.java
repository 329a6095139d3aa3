package org.lass.learning;

import org.lass.features.LabelRule;
import org.lass.sampling.BucketObserver;
import org.lass.sampling.BucketPhases;
import org.lass.sampling.RenderPlan;
import org.lass.sampling.RenderSession;

/**
 * A render that learns inside itself: {@code patches} small patches spread over the image
 * ({@link LearnPatches}) first at full depth, each handed to {@code observer} (the training
 * instances and the quality match, in patch order), then {@code learner} on the calling thread,
 * then every bucket with the policy it returns, taking the patches' samples instead of tracing
 * them again. One Sunflow render call, one image: the sampler starts it as the session's {@link
 * RenderPlan}.
 *
 * <p>The first patches are a probe: {@link LearnBudget} prices the learning against the rule
 * from them, and the render either traces as many more as pay for themselves or renders every
 * bucket with Sunflow's rule at once, without calling {@code learner}.
 *
 * @param patches the most patches to trace (fewer when the image has fewer cells that hold one)
 * @param rule the label rule (the probe's oracle)
 * @param trains whether the learner trains (or only matches a given model's cutoff)
 * @param frames the frames the learned model will render (the first frame of {@code -anim} learns for all)
 * @param budgeted whether the probe decides how many patches to trace (else all of them: a share
 *     the user gave)
 * @param observer sees the patches only, with sequence numbers 0, 1, ... in patch order
 * @param learner makes the buckets' policy
 * @param aimedCap the most patches the match's aim may grow them to ({@link Learner#aimPatches}):
 *     {@code patches} for none
 */
public final class LearnPlan implements RenderPlan {
    private final int patches;
    private final LabelRule rule;
    private final boolean trains;
    private final int frames;
    private final boolean budgeted;
    private final BucketObserver observer;
    private final Learner learner;
    private final int aimedCap;
    /** What the probe decided, once it has ({@link LearningPhase}). */
    private volatile LearnBudget.Estimate budget;

    public LearnPlan(int patches, LabelRule rule, boolean trains, int frames, boolean budgeted,
                     BucketObserver observer, Learner learner, int aimedCap) {
        if (patches < 1) {
            throw new IllegalArgumentException("a learning plan needs at least one patch, got " + patches);
        }
        if (aimedCap < patches) {
            throw new IllegalArgumentException("the aim's cap of " + aimedCap + " patches is below the " + patches
                + " planned");
        }
        if (rule == null || observer == null || learner == null) {
            throw new IllegalArgumentException("a learning plan needs an observer and a learner");
        }
        this.patches = patches;
        this.rule = rule;
        this.trains = trains;
        this.frames = frames;
        this.budgeted = budgeted;
        this.observer = observer;
        this.learner = learner;
        this.aimedCap = aimedCap;
    }

    /** A plan whose patches do not grow for the match's aim. */
    public LearnPlan(int patches, LabelRule rule, boolean trains, int frames, boolean budgeted,
                     BucketObserver observer, Learner learner) {
        this(patches, rule, trains, frames, budgeted, observer, learner, patches);
    }

    public int patches() {
        return patches;
    }

    public LabelRule rule() {
        return rule;
    }

    public boolean trains() {
        return trains;
    }

    public int frames() {
        return frames;
    }

    public boolean budgeted() {
        return budgeted;
    }

    public BucketObserver observer() {
        return observer;
    }

    public Learner learner() {
        return learner;
    }

    public int aimedCap() {
        return aimedCap;
    }

    /** What this plan's probe decided ({@link LearnBudget}), or null before it did (or without a render). */
    public LearnBudget.Estimate budget() {
        return budget;
    }

    void budget(LearnBudget.Estimate estimate) {
        this.budget = estimate;
    }

    /** What the probe of {@code session}'s learning plan decided, or null (no learning plan, or not yet). */
    public static LearnBudget.Estimate budgetOf(RenderSession session) {
        return session.learnPlan() instanceof LearnPlan plan ? plan.budget() : null;
    }

    @Override
    public String describe() {
        return String.format("%d patches of %dx%d pixels at full depth first", patches, LearnPatches.SIDE,
            LearnPatches.SIDE);
    }

    @Override
    public Throwable render(BucketPhases phases) {
        return LearningPhase.render(this, phases);
    }
}
