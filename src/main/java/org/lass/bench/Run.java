package org.lass.bench;

import java.io.PrintStream;
import java.nio.file.Path;

import org.lass.features.LabelRule;
import org.lass.image.ImageBuffer;
import org.lass.render.ImageSettings;
import org.lass.render.Io;
import org.lass.render.LabelSettings;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.render.RenderResult;
import org.lass.render.Rendered;
import org.lass.sampling.RenderSession;

/**
 * One bench render, made as every front end makes one: a {@link RenderJob} of lass's sampler with a
 * session the bench prepared ({@link PolicyChoice.Prepared}: its policies, observers and replays are
 * the bench's experiment), or of Sunflow's stock bucket sampler; read from its {@link RenderResult}.
 *
 * @param result the render's figures
 * @param image the colours as written (divided by coverage, {@code CapturingDisplay#toWrittenLinearImage}),
 *     as lass's renders are measured
 * @param samplesPerPixel primary samples per pixel of lass's sampler, null for Sunflow's
 */
public record Run(RenderResult result, ImageBuffer image, int[] samplesPerPixel) {
    /** Sunflow's default contrast threshold: what lass's contrast policy replays are compared with. */
    static final float CONTRAST = 0.1f;

    /** Renders {@code scene} with lass's sampler and {@code session} at {@code image} (contrast 0.1). */
    public static Run lass(Path scene, ImageSettings image, RenderSession session, PrintStream log) {
        return lass(scene, image, LabelSettings.DEFAULT, session, log);
    }

    /** As {@link #lass(Path, ImageSettings, RenderSession, PrintStream)}, an oracle session of {@code rule}. */
    public static Run oracle(Path scene, ImageSettings image, LabelRule rule, RenderSession session, PrintStream log) {
        return lass(scene, image, new LabelSettings(rule.kind(), rule.threshold(), rule.levelScale()), session, log);
    }

    private static Run lass(Path scene, ImageSettings image, LabelSettings labels, RenderSession session,
                            PrintStream log) {
        return render(RenderJob.of(scene).withImage(image.withContrast(CONTRAST)).withLabels(labels)
            .withPolicy(new PolicyChoice.Prepared(session)), log);
    }

    /** Renders with Sunflow's own bucket sampler at {@code aa min max} and the given contrast. */
    public static Run stock(Path scene, ImageSettings image, int aaMin, int aaMax, float contrast, PrintStream log) {
        return render(RenderJob.of(scene).withImage(image.withAntiAliasing(aaMin, aaMax).withSampler("bucket")
            .withContrast(contrast)), log);
    }

    /** The render's frame, with the scene it loaded (for its hash and shading cache). */
    static Rendered rendered(RenderJob job, PrintStream log) {
        return job.renderOne(new Io(new PrintStream(PrintStream.nullOutputStream()), log));
    }

    private static Run render(RenderJob job, PrintStream log) {
        return of(rendered(job, log));
    }

    /** What the bench reads of a rendered frame. */
    static Run of(Rendered frame) {
        return new Run(frame.render(), frame.image().toWrittenLinearImage(), frame.samplesPerPixel());
    }

    /** Primary samples per pixel: the grid's for lass's sampler (a replay traces none), else Sunflow's eye rays. */
    public double primarySamplesPerPixel() {
        return result.lass() != null ? result.lass().gridSamplesPerPixel() : result.samples().primarySamplesPerPixel();
    }

    public double totalRays() {
        return result.samples().totalRays();
    }

    public double wallSeconds() {
        return result.wallTimeSeconds();
    }

    /** Share of the render's thread time spent in the refine policy (lass renders only). */
    public double policyShare() {
        return result.lass() == null ? Double.NaN : result.lass().policyShare();
    }
}
