package org.lass.flags;

import org.lass.render.UsageException;

import picocli.CommandLine.Option;

/**
 * {@code --quality DB}: render to a PSNR instead of to Sunflow's threshold. A picocli mixin of
 * {@code lass render} (and so of {@code lass spark}'s render flags) and {@code lass preview}; unset
 * it is null. Which policies take a target is {@code render.PolicyChoice#withQuality}'s rule, the
 * value's is {@link org.lass.render.Checks#requireQuality}'s; {@link #requireBeside} refuses the flag
 * combinations a job cannot hold, with render's messages.
 */
public final class QualityFlag {
    @Option(names = "--quality", paramLabel = "DB",
        description = "Render to this PSNR against the full-depth render (peak 1, dB, in (0, 100]) instead of to a "
            + "threshold: learn as --learn does (with --adaptive MODEL, match that model instead), then render the "
            + "buckets in waves spread over the image with whichever of the model and Sunflow's rule the held-out "
            + "patches find cheaper at DB, each wave's setting corrected by what the waves before it measured of their own error. The "
            + "summary states the image's estimated PSNR with its 90%% interval and whether the target holds.")
    public Double quality;

    /**
     * Refuses {@code --quality} beside a built-in policy, a training render or {@code --cutoff}
     * (the target sets the cutoff). The preview's {@code --policy learn} is {@code --learn}.
     */
    public void requireBeside(PolicyFlags mode, Double cutoff) {
        if (quality == null) {
            return;
        }
        boolean policy = mode != null && mode.policy != null && mode.policy != PolicyName.LEARN;
        boolean train = mode != null && mode.train != null;
        if (policy || train) {
            throw new UsageException("--quality learns or matches a model: use it alone, with --learn or with --adaptive"
                + " MODEL, not with --" + (policy ? "policy" : "train"));
        }
        if (cutoff != null) {
            throw new UsageException("--quality sets the cutoff: give --quality or --cutoff, not both");
        }
    }
}
