package org.lass.learning;

import org.lass.sampling.PolicyFactory;
import org.lass.sampling.SamplerSettings;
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
     * Called once after the probe's patches when {@link #settlesOnProbe}: whether the learner needs
     * no further patch (a stored model whose cutoff the probe's patches
     * confirm, {@link StoredCutoff}), so that the render traces no more and {@link #learn} renders
     * the buckets with what it has, whatever the probe's budget decided. It must depend on the
     * patches alone, not on time.
     */
    default boolean settledByProbe(SamplerSettings settings) throws Exception {
        return false;
    }

    /**
     * Whether {@link #settledByProbe} may say yes: the probe then traces all its patches when their
     * cost is within the allowance its first ones show (a stored model is paid for already: no
     * training is priced), else the render goes to the rule after those.
     */
    default boolean settlesOnProbe() {
        return false;
    }

    /**
     * Called once after a share of the patches ({@link LearningPhase#EARLY_SHARE}): whether a model
     * of the patches so far plainly cannot win (not even its most refining cutoff reaches the rule's
     * quality on the held-out ones), so that the render skips the other patches and {@link #learn}
     * hands the buckets to the rule. It must depend on the patches alone, not on time.
     */
    default boolean cannotWin(SamplerSettings settings) throws Exception {
        return false;
    }

    /**
     * Called after {@link #cannotWin} said no: how many patches in all would make the cheapest render,
     * weighing what the match's bound costs on the held-out patches so far (it narrows as one over
     * the root of their number) against what each further patch costs beyond the rule; 0 when it
     * has no figure. The render traces more only when this is above the budget's count, up to the
     * plan's cap. Like {@link #cannotWin} it must depend on the patches alone.
     *
     * @param budget the probe's estimate (a patch's cost beyond the rule, the rule's samples over the image)
     */
    default int aimPatches(SamplerSettings settings, LearnBudget.Estimate budget) {
        return 0;
    }

    /** The control that sets the buckets' policy wave by wave after {@link #learn}, or null (one policy for all). */
    default WaveControl waves() {
        return null;
    }

    /**
     * A learner that hands every step to {@link #delegate}, for a wrapper that adds to some of them
     * (a frame's bookkeeping, the preview's phase lines): a step added to {@link Learner} is
     * forwarded here once, and no wrapper falls back to a default its learner does not have.
     */
    interface Forwarding extends Learner {
        Learner delegate();

        @Override
        default PolicyFactory learn(SamplerSettings settings) throws Exception {
            return delegate().learn(settings);
        }

        @Override
        default boolean settledByProbe(SamplerSettings settings) throws Exception {
            return delegate().settledByProbe(settings);
        }

        @Override
        default boolean settlesOnProbe() {
            return delegate().settlesOnProbe();
        }

        @Override
        default boolean cannotWin(SamplerSettings settings) throws Exception {
            return delegate().cannotWin(settings);
        }

        @Override
        default int aimPatches(SamplerSettings settings, LearnBudget.Estimate budget) {
            return delegate().aimPatches(settings, budget);
        }

        @Override
        default WaveControl waves() {
            return delegate().waves();
        }
    }
}
