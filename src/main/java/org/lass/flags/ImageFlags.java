package org.lass.flags;

import org.lass.render.ImageSettings;
import org.lass.scene.RenderOptions;
import org.lass.sampling.SunflowDefaults;

import picocli.CommandLine.Option;

/**
 * The image flags every front end that renders takes, with Sunflow's names: anti-aliasing depths,
 * resolution, render threads and the log's verbosity. A picocli mixin of {@code lass render} (and
 * so of {@code lass spark}'s render flags) and {@code lass preview}; the values are checked by
 * render's one rule ({@link #checked()}), so a bad value gets the same message from each. A repeated
 * flag's last value wins, as in Sunflow.
 */
public final class ImageFlags {
    /** Scene-default marker used in help texts. */
    public static final String SCENE_DEFAULT = "Default: the scene's value";

    @Option(names = "-aa", arity = "2", paramLabel = "MIN MAX", hideParamSyntax = true,
        description = "Anti-aliasing depths: MIN coarsest, MAX finest (" + RenderOptions.MIN_AA_DEPTH + ".."
            + RenderOptions.MAX_AA_DEPTH + "; 2^D subpixels per pixel side). " + SCENE_DEFAULT + " (Sunflow: "
            + SunflowDefaults.AA_MIN + " " + SunflowDefaults.AA_MAX + ").")
    public int[] antiAliasing;

    @Option(names = "-resolution", arity = "2", paramLabel = "W H", hideParamSyntax = true,
        description = "Image width and height in pixels (1.." + RenderOptions.MAX_RESOLUTION + "). " + SCENE_DEFAULT
            + " (Sunflow: " + SunflowDefaults.WIDTH + " " + SunflowDefaults.HEIGHT + ").")
    public int[] resolution;

    @Option(names = "-threads", paramLabel = "N",
        description = "Render threads, 0 for one per core. " + SCENE_DEFAULT + " (Sunflow: " + SunflowDefaults.THREADS
            + ").")
    public Integer threads;

    @Option(names = "-v", paramLabel = "LEVEL", defaultValue = "" + ImageSettings.DEFAULT_VERBOSITY,
        description = "Sunflow log verbosity: 0 none, 1 errors, 2 warnings, 3 info, 4 details (and stack traces)."
            + " Default: ${DEFAULT-VALUE}.")
    public int verbosity = ImageSettings.DEFAULT_VERBOSITY;

    /** Width and height asked for (the last -resolution), or null. */
    public int[] size() {
        return lastPair(resolution);
    }

    /** The anti-aliasing depths asked for (the last -aa), or null. */
    public int[] depths() {
        return lastPair(antiAliasing);
    }

    /** {@code base} with these flags' values; not checked yet (see {@link #checked()}). */
    public ImageSettings applyTo(ImageSettings base) {
        ImageSettings s = base.withVerbosity(verbosity).withThreads(threads);
        int[] size = size();
        if (size != null) {
            s = s.withResolution(size[0], size[1]);
        }
        int[] depths = depths();
        if (depths != null) {
            s = s.withAntiAliasing(depths[0], depths[1]);
        }
        return s;
    }

    /**
     * The scene's settings with these flags' values, checked as a render checks them (Sunflow's
     * option ranges, {@link org.lass.scene.RenderOptions#validate}, and the verbosity's).
     *
     * @throws org.lass.render.UsageException or {@link org.lass.scene.RenderOptionException} with render's message
     */
    public ImageSettings checked() {
        ImageSettings s = applyTo(ImageSettings.SCENE);
        s.toRenderOptions().validate();
        return s;
    }

    private static int[] lastPair(int[] values) {
        return values == null ? null : new int[] {values[values.length - 2], values[values.length - 1]};
    }
}
