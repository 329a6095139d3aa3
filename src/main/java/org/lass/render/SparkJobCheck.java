package org.lass.render;

import org.lass.sampling.LassSampler;
import org.lass.sampling.Policies;

/**
 * What a distributed render ({@code lass spark}) refuses of a {@link RenderJob}, checked once for
 * the driver and again for each task: the flags it cannot take, {@code -anim}'s range and file
 * name, and Sunflow's other samplers; a checked job renders with lass's sampler.
 */
final class SparkJobCheck {
    /** Flags of {@code lass render} that make no sense for a distributed render. */
    private static final String UNSUPPORTED = "--train, --heatmap, --reference, --preview, -buildonly, -ipr, -showaa";

    private SparkJobCheck() {
    }

    /** Refuses what a distributed render cannot do; the job with lass's sampler (contrast without a lass policy). */
    static RenderJob check(RenderJob job, BucketRender.Stage stage) {
        ImageSettings r = job.image();
        Outputs o = job.outputs();
        if (job.policy() instanceof PolicyChoice.Train || o.heatmap() != null || o.reference() != null || r.buildOnly()
            || "ipr".equals(r.sampler()) || r.showAntiAliasing()) {
            throw new UsageException("lass spark does not take " + UNSUPPORTED + " (render locally for those)");
        }
        if (job.policy() instanceof PolicyChoice.Prepared) {
            throw new UsageException("lass spark renders a job's own policy: a prepared session stays in its process");
        }
        RenderJob.Frames frames = job.frames();
        if (frames != null && stage == BucketRender.Stage.RENDER) {
            int start = frames.start();
            int end = frames.end();
            if (start > end || start < 0 || (long) end - start >= RenderJob.Frames.MAX) {
                throw new UsageException("-anim " + start + " " + end + ": give 0 <= START <= END, at most "
                    + RenderJob.Frames.MAX + " frames");
            }
            if (job.policy() instanceof PolicyChoice.Learn l) {
                throw new UsageException("lass spark does not take " + (l.quality() != null ? "--quality without"
                    + " --adaptive MODEL" : "--learn") + " with -anim yet: learn on one frame with --save-model, then"
                    + " lass spark -anim ... --adaptive MODEL" + (l.quality() != null ? " --quality DB" : ""));
            }
            if (o.image() != null && start < end && !o.image().getFileName().toString().contains("#")) {
                throw new UsageException("-anim writes one image per frame: put a # for the frame number in -o's file"
                    + " name, e.g. -o frame.#.png");
            }
        }
        if (r.sampler() != null && !r.sampler().equals(LassSampler.NAME) && !r.sampler().equals("bucket")) {
            throw new UsageException("lass spark renders with lass's bucket sampler, not -sampler " + r.sampler());
        }
        RenderJob checked = job.withImage(r.withSampler(null));
        if (!checked.usesLassSampler()) {
            checked = checked.withPolicy(new PolicyChoice.BuiltIn(Policies.CONTRAST));
        }
        new LassRun(checked).validate();
        return checked;
    }
}
