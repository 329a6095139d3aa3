package org.lass.gui;

import java.nio.file.Path;
import java.util.Objects;

import org.lass.learning.LearnPatches;
import org.lass.training.RenderDefaults;
import org.lass.render.Backend;
import org.lass.render.ImageSettings;
import org.lass.render.UsageException;
import org.lass.sampling.Policies;

/**
 * A policy as the window offers it in its policy boxes: a {@link org.lass.render.PolicyChoice}, the
 * one the render job renders with, plus what only the window needs, a display name and two
 * preview-only ways to show a render: Sunflow's progressive {@code ipr} sampler (render's
 * {@code -sampler ipr}) and a training pass shown with the full policy ({@code --train}, which
 * the preview does not train). No rules here: values are checked when the job is
 * ({@link org.lass.render.RenderJob#checked()}), with render's messages.
 *
 * @param policy what the render job renders with
 * @param sampler Sunflow's sampler for {@link org.lass.render.PolicyChoice.Stock} ({@code ipr}), else null
 * @param trainTarget the model file a training render would write ({@code --train}), else null
 */
public record PreviewChoice(org.lass.render.PolicyChoice policy, String sampler, Path trainTarget) {
    /** Sunflow's progressive sampler, for a quick look (no lass sampler, no sample counts). */
    public static final String IPR = "ipr";

    public PreviewChoice {
        Objects.requireNonNull(policy, "policy");
        if (sampler != null && !(policy instanceof org.lass.render.PolicyChoice.Stock)) {
            throw new IllegalArgumentException("a sampler goes with Sunflow's own sampling only, not " + policy);
        }
        if (trainTarget != null && !policy.equals(new org.lass.render.PolicyChoice.BuiltIn(Policies.FULL))) {
            throw new IllegalArgumentException("a training pass is shown with the full policy, not " + policy);
        }
    }

    /** The window's name for {@code policy} (Sunflow's own sampling with {@code sampler}, or the scene's when null). */
    public static PreviewChoice of(org.lass.render.PolicyChoice policy, String sampler) {
        return new PreviewChoice(policy, policy instanceof org.lass.render.PolicyChoice.Stock ? sampler : null, null);
    }

    /** A built-in policy. */
    public static PreviewChoice builtIn(Policies policy) {
        return of(new org.lass.render.PolicyChoice.BuiltIn(policy), null);
    }

    /**
     * A built-in policy by name: full, contrast or oracle.
     *
     * @throws UsageException for another name, with render's message (the list of names)
     */
    public static PreviewChoice named(String name) {
        try {
            return builtIn(Policies.parse(name));
        } catch (IllegalArgumentException e) {
            throw new UsageException(e.getMessage());
        }
    }

    /** The learned policy of a model file ({@code --adaptive}, render's default back end); {@code cutoff} null for the model's own. */
    public static PreviewChoice learned(Path model, Double cutoff) {
        return of(new org.lass.render.PolicyChoice.Learned(model, cutoff, Backend.AUTO), null);
    }

    /** {@code render --learn}'s two phases, with its defaults. */
    public static PreviewChoice learn() {
        return of(new org.lass.render.PolicyChoice.Learn(null, null, Backend.AUTO), null);
    }

    /** Sunflow's progressive {@code ipr} sampler. */
    public static PreviewChoice ipr() {
        return of(new org.lass.render.PolicyChoice.Stock(), IPR);
    }

    /** The full policy, as the training pass renders, with a note on how to train. */
    public static PreviewChoice training(Path target) {
        return new PreviewChoice(new org.lass.render.PolicyChoice.BuiltIn(Policies.FULL), null,
            Objects.requireNonNull(target, "target"));
    }

    /** The default ({@link org.lass.flags.PolicyName#PREVIEW_DEFAULT}): Sunflow's contrast rule. */
    public static PreviewChoice defaults() {
        return builtIn(org.lass.flags.PolicyName.PREVIEW_DEFAULT);
    }

    /** Whether this is {@code --learn}. */
    public boolean isLearn() {
        return policy instanceof org.lass.render.PolicyChoice.Learn;
    }

    /** Whether this is Sunflow's progressive sampler. */
    public boolean isIpr() {
        return IPR.equals(sampler);
    }

    /** Whether this is the built-in {@code p} (not a training pass). */
    public boolean is(Policies p) {
        return trainTarget == null && policy.equals(new org.lass.render.PolicyChoice.BuiltIn(p));
    }

    /** Whether a quality target applies: {@code --learn} or a model (which then matches its cutoff). */
    public boolean takesQuality() {
        return policy instanceof org.lass.render.PolicyChoice.Learn
            || policy instanceof org.lass.render.PolicyChoice.Learned
            || policy instanceof org.lass.render.PolicyChoice.Match;
    }

    /** The same choice rendering to {@code quality} dB, null for none (render's rule: {@link org.lass.render.PolicyChoice#withQuality}). */
    public PreviewChoice withQuality(Double quality) {
        return new PreviewChoice(policy.withQuality(quality), sampler, trainTarget);
    }

    /** The image settings of a render with this choice: Sunflow's sampler for its own sampling, lass's otherwise. */
    ImageSettings image(ImageSettings base) {
        return base.withSampler(policy instanceof org.lass.render.PolicyChoice.Stock ? sampler : null);
    }

    /** A short description for the policy boxes and the title bar. */
    public String describe() {
        String quality = policy.quality() == null ? "" : " to " + policy.quality() + " dB";
        org.lass.render.PolicyChoice p = policy;
        if (p instanceof org.lass.render.PolicyChoice.BuiltIn b) {
            return trainTarget != null ? "full (the training pass of " + trainTarget.getFileName() + ")" : b.policy().id();
        }
        if (p instanceof org.lass.render.PolicyChoice.Learned l) {
            return "learned " + fileName(l.model()) + (l.cutoff() == null ? "" : " (cutoff " + l.cutoff() + ")");
        }
        if (p instanceof org.lass.render.PolicyChoice.Match m) {
            return "learned " + fileName(m.model()) + ", cutoff matched in the render" + quality;
        }
        if (p instanceof org.lass.render.PolicyChoice.Learn) {
            return "learn (full-depth " + LearnPatches.SIDE + "x" + LearnPatches.SIDE + " patches on up to "
                + LearnPatches.DEFAULT_SHARE + " of the pixels, " + RenderDefaults.LEARN_CLASSIFIER + ", "
                + (quality.isEmpty() ? "cutoff matched to contrast)" : "rendered" + quality + ")");
        }
        if (p instanceof org.lass.render.PolicyChoice.Train t) {
            return "train " + fileName(t.model());
        }
        return isIpr() ? "ipr (Sunflow's progressive sampler)" : "Sunflow's " + (sampler == null ? "scene sampler" : sampler);
    }

    /** The standing note for the status line, or null. */
    public String note() {
        if (trainTarget == null) {
            return null;
        }
        return "training pass shown with the full policy; train from the command line: ./lass render SCENE --train "
                + trainTarget;
    }

    @Override
    public String toString() {
        return describe();
    }

    private static String fileName(Path file) {
        return file == null || file.getFileName() == null ? "model" : file.getFileName().toString();
    }
}
