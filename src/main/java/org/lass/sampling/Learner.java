package org.lass.sampling;

/**
 * The step between the two phases of a render that learns ({@link LearnPlan}): called once on
 * the rendering thread after the last full-depth patch, it turns what the plan's observer kept
 * into the policy of the remaining buckets.
 */
@FunctionalInterface
public interface Learner {
    /**
     * @param settings the render's grid settings
     * @return the policy factory of the adaptive buckets
     */
    PolicyFactory learn(SamplerSettings settings) throws Exception;

    /**
     * Called once after a share of the patches ({@link LearningPhase#EARLY_SHARE}): whether a model
     * of the patches so far plainly cannot win (not even its most refining cutoff reaches the rule's
     * quality on the held-out ones), so that the render skips the other patches and {@link #learn}
     * hands the buckets to the rule. It must depend on the patches alone, not on time.
     */
    default boolean cannotWin(SamplerSettings settings) throws Exception {
        return false;
    }

    /** The control that sets the buckets' policy wave by wave after {@link #learn}, or null (one policy for all). */
    default WaveControl waves() {
        return null;
    }
}
