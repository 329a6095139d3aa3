package org.lass.testkit;

import java.nio.file.Path;

import org.lass.render.ImageSettings;
import org.lass.render.Outputs;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.sampling.Policies;

/**
 * Typed jobs for tests, put together from shared pieces (a shipped scene, a small image, a policy,
 * an output), so that no test builds a command line to say the same. Run them with {@link JobRun}.
 */
public final class Jobs {
    private Jobs() {
    }

    /** A scene shipped in {@code scenes/}, e.g. {@code "edges.sc"} or {@code "hard/empty.sc"}. */
    public static Path scene(String relative) {
        return ProjectDir.resolve("scenes/" + relative);
    }

    /** {@code scenes/RELATIVE} with its own settings, Sunflow's own sampler, nothing written. */
    public static RenderJob of(String relative) {
        return RenderJob.of(scene(relative));
    }

    /** {@code w} x {@code h} pixels at depths {@code aaMin} to {@code aaMax}, Sunflow's log off (-v 0). */
    public static ImageSettings image(int w, int h, int aaMin, int aaMax) {
        return quiet().withResolution(w, h).withAntiAliasing(aaMin, aaMax);
    }

    /** The scene's own settings with Sunflow's log off (-v 0). */
    public static ImageSettings quiet() {
        return ImageSettings.SCENE.withVerbosity(0);
    }

    /** {@code s} with {@code n} samples per subpixel ({@code -samples N}). */
    public static ImageSettings withSamples(ImageSettings s, Integer n) {
        return new ImageSettings(s.width(), s.height(), s.aaMin(), s.aaMax(), s.threads(), s.sampler(), s.filter(),
            s.contrast(), n, s.bucketSize(), s.bucketOrder(), s.lowPriority(), s.showAntiAliasing(),
            s.noGlobalIllumination(), s.noCaustics(), s.pathGiSamples(), s.quickShader(), s.quickAmbientOcclusion(),
            s.verbosity(), s.progress(), s.buildOnly());
    }

    /** One of lass's built-in policies ({@code --policy NAME}). */
    public static PolicyChoice policy(Policies p) {
        return new PolicyChoice.BuiltIn(p);
    }

    /** Only the image written, to {@code file} ({@code -o FILE}). */
    public static Outputs writing(Path file) {
        return Outputs.NONE.withImage(file);
    }
}
