package org.lass.render;

import org.lass.metrics.ErrorReport;
import org.lass.model.ModelFile;
import org.lass.sampling.RenderSession;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderStats;
import org.lass.scene.RenderSummary;

/**
 * One frame a {@link RenderJob} rendered: the scene, its pixels, its cost, lass's session (null for
 * Sunflow's own sampler), the typed result its summary is printed from, and the model a learning
 * render trained or matched, with the cutoff it rendered at (null when it learned none), so a caller
 * need not write it to a file to read it back.
 */
public record Rendered(LoadedScene scene, CapturingDisplay image, RenderStats stats, RenderSession session,
                       RenderResult render, ModelFile learnedModel) {
    /** The error against the reference, or null without one. */
    public ErrorReport error() {
        return render.reference() == null ? null : render.reference().error();
    }

    /** Primary samples per pixel, row by row from the top, of lass's sampler; null for Sunflow's own. */
    public int[] samplesPerPixel() {
        return session == null ? null : session.samplesPerPixel();
    }

    /** The summary lines, formatted from {@link #render}. */
    public RenderSummary summary() {
        return SummaryText.of(render);
    }

    /**
     * This frame's scene rendered again, as it was set up, with a session the caller prepared (the
     * pixel inspector's replay of one bucket, {@link RenderSession#onlyBuckets}): lass's sampler, the
     * same loaded scene (not the file again, which may have changed), nothing written. Runs Sunflow on
     * the calling thread; one render of a scene at a time.
     */
    public Rendered renderAgain(RenderSession replay) {
        return PreparedRender.again(this, replay);
    }

    Rendered withRender(RenderResult r) {
        return new Rendered(scene, image, stats, session, r, learnedModel);
    }
}
