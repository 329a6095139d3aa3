package org.lass.flags;

import org.lass.training.RenderDefaults;

import picocli.CommandLine.Option;

/**
 * {@code --cutoff}: where a model's output turns into "refine". A picocli mixin of
 * {@code lass render}, {@code lass preview} and {@code lass train}; unset it is null, and each
 * mode's default applies ({@link RenderDefaults#CUTOFF} unless a model or the match sets one). The
 * value's rules are {@link org.lass.render.Checks}'s.
 */
public final class CutoffFlag {
    @Option(names = "--cutoff", paramLabel = "P",
        description = "With --adaptive or --learn: refine when the model's probability of refine is at least P "
            + "(default: the model's own, else " + RenderDefaults.CUTOFF + "; with --learn the one whose error on the"
            + " held-out patches matches Sunflow's contrast rule at the render's -contrast, with fewest samples); "
            + "for a model of the label score, when the predicted score is at least P*F^level (default: the model's "
            + "label threshold T and level scale F). With --train and lass train --report: the cutoff of the "
            + "report's headline figures (default: " + RenderDefaults.CUTOFF + ").")
    public Double cutoff;

    /**
     * Refuses {@code --cutoff} beside a policy that has no cutoff (a built-in policy, Sunflow's own
     * sampler), with render's message; the preview's {@code --policy learn} is {@code --learn}.
     */
    public void requireBeside(PolicyFlags mode) {
        boolean learns = mode != null && (mode.learn || mode.policy == PolicyName.LEARN);
        if (cutoff != null && (mode == null || mode.adaptive == null && mode.train == null && !learns)) {
            throw new org.lass.render.UsageException("--cutoff needs --adaptive MODEL or --learn (or --train, for the"
                + " report's headline figures)");
        }
    }

    /** The cutoff asked for, else {@code otherwise}. */
    public double orElse(double otherwise) {
        return cutoff == null ? otherwise : cutoff;
    }
}
