package org.lass.sampling;

/**
 * A render that learns inside itself: {@code patches} small patches spread over the image
 * ({@link LearnPatches}) first at full depth, each handed to {@code observer} (the training
 * instances and the quality match, in patch order), then {@code learner} on the calling thread,
 * then every bucket with the policy it returns, taking the patches' samples instead of tracing
 * them again. One Sunflow render call, one image.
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
public record LearnPlan(int patches, org.lass.features.LabelRule rule, boolean trains, int frames, boolean budgeted,
                        BucketObserver observer, Learner learner, int aimedCap) {
    public LearnPlan {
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
    }

    /** A plan whose patches do not grow for the match's aim. */
    public LearnPlan(int patches, org.lass.features.LabelRule rule, boolean trains, int frames, boolean budgeted,
                     BucketObserver observer, Learner learner) {
        this(patches, rule, trains, frames, budgeted, observer, learner, patches);
    }
}
