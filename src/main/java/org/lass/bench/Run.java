package org.lass.bench;

import org.lass.image.ImageBuffer;
import org.lass.sampling.LassSampler;
import org.lass.sampling.RenderSession;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.RenderStats;
import org.lass.scene.Renderer;

/** One render of a loaded scene, by lass's sampler with a session or by Sunflow's stock sampler. */
public record Run(ImageBuffer image, RenderStats stats, RenderSession session, int[] samplesPerPixel) {

    /** Settings every bench render shares; each run sets them all so nothing leaks between runs. */
    public record Grid(int width, int height, int aaMin, int aaMax, String filter, int threads) {
        RenderOptions options(String sampler, float contrast) {
            return new RenderOptions().resolution(width, height).antiAliasing(aaMin, aaMax).filter(filter)
                .sampler(sampler).threads(threads).contrast(contrast).jitter(false);
        }
    }

    /** Renders with lass's sampler and the given session (registered for the render only). */
    public static Run lass(LoadedScene scene, Grid grid, RenderSession session) {
        LassSampler.register();
        session.register();
        try {
            RenderOptions o = grid.options(LassSampler.NAME, 0.1f).parameter(RenderSession.OPTION, session.id());
            scene.apply(o);
            CapturingDisplay display = new CapturingDisplay();
            RenderStats stats = Renderer.render(scene, display);
            return new Run(display.toLinearImage(), stats, session, session.samplesPerPixel());
        } finally {
            session.unregister();
        }
    }

    /** Renders with Sunflow's own bucket sampler at {@code aa min max} and the given contrast. */
    public static Run stock(LoadedScene scene, Grid grid, int aaMin, int aaMax, float contrast) {
        Grid g = new Grid(grid.width(), grid.height(), aaMin, aaMax, grid.filter(), grid.threads());
        scene.apply(g.options("bucket", contrast));
        CapturingDisplay display = new CapturingDisplay();
        RenderStats stats = Renderer.render(scene, display);
        return new Run(display.toLinearImage(), stats, null, null);
    }

    public double primarySamplesPerPixel() {
        return session != null ? session.primarySamplesPerPixel() : stats.primarySamplesPerPixel();
    }

    public double wallSeconds() {
        return stats.wallTimeSeconds();
    }

    /** Share of the render's thread time spent in the refine policy (lass renders only). */
    public double policyShare() {
        return session == null ? Double.NaN : session.policyShare();
    }
}
