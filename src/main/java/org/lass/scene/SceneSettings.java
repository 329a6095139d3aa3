package org.lass.scene;

import java.lang.reflect.Method;

import org.lass.sampling.SunflowDefaults;
import org.sunflow.SunflowAPI;
import org.sunflow.core.Options;

/**
 * The render settings a scene will be rendered with: its own {@code image} block merged with the
 * overrides, with Sunflow's defaults where neither sets a value.
 *
 * <p>Read back, never asked for: the overrides are {@link RenderOptions} (from a job's
 * {@code render.ImageSettings}); this is what Sunflow's options hold after they and the scene's
 * block are applied, raw, for the summary, the result and the memory estimate. The sample grid the
 * sampler lays out of the same options, with Sunflow's clamping, is {@code sampling.SamplerSettings}.
 *
 * @param width image width in pixels
 * @param height image height in pixels
 * @param aaMin coarsest anti-aliasing depth
 * @param aaMax finest anti-aliasing depth
 * @param samples samples per sub-pixel ({@code aa.samples})
 * @param contrast contrast threshold ({@code aa.contrast})
 * @param jitter whether sample positions are jittered
 * @param filter pixel filter name
 * @param sampler image sampler name
 * @param bucketSize bucket size in pixels
 * @param bucketOrder bucket order name
 * @param threads render threads (0: one per core)
 */
public record SceneSettings(int width, int height, int aaMin, int aaMax, int samples, float contrast,
        boolean jitter, String filter, String sampler, int bucketSize, String bucketOrder, int threads) {

    /** Sunflow's defaults when neither the scene nor an override sets a value ({@link SunflowDefaults}). */
    public static final SceneSettings SUNFLOW_DEFAULTS = new SceneSettings(SunflowDefaults.WIDTH, SunflowDefaults.HEIGHT,
            SunflowDefaults.AA_MIN, SunflowDefaults.AA_MAX, SunflowDefaults.SAMPLES, SunflowDefaults.CONTRAST,
            SunflowDefaults.JITTER, SunflowDefaults.FILTER, SunflowDefaults.SAMPLER, SunflowDefaults.BUCKET_SIZE,
            SunflowDefaults.BUCKET_ORDER, SunflowDefaults.THREADS);

    /** Reads the settings from the scene's options object (Sunflow keeps it private). */
    public static SceneSettings read(SunflowAPI api) {
        Options options = lookupOptions(api);
        SceneSettings d = SUNFLOW_DEFAULTS;
        if (options == null) {
            return d;
        }
        return new SceneSettings(
                options.getInt("resolutionX", d.width()),
                options.getInt("resolutionY", d.height()),
                options.getInt("aa.min", d.aaMin()),
                options.getInt("aa.max", d.aaMax()),
                options.getInt("aa.samples", d.samples()),
                options.getFloat("aa.contrast", d.contrast()),
                options.getBoolean("aa.jitter", d.jitter()),
                options.getString("filter", d.filter()),
                options.getString("sampler", d.sampler()),
                options.getInt("bucket.size", d.bucketSize()),
                options.getString("bucket.order", d.bucketOrder()),
                options.getInt("threads", d.threads()));
    }

    /**
     * Whether the scene's global illumination engine keeps a shading cache filled in render order
     * (Sunflow's irradiance cache, {@code gi.engine irr-cache}): sample values then depend on the
     * tracing order, so replays and context-ordered renders are not exact.
     */
    public static boolean usesOrderDependentCache(SunflowAPI api) {
        Options options = lookupOptions(api);
        return options != null && "irr-cache".equals(options.getString("gi.engine", null));
    }

    /**
     * The scene's Sunflow options as the next render will read them (its image block and the
     * overrides applied), for components that read their settings the way Sunflow's do.
     */
    public static Options options(SunflowAPI api) {
        Options options = lookupOptions(api);
        return options != null ? options : new Options();
    }

    private static Options lookupOptions(SunflowAPI api) {
        try {
            Method lookup = SunflowAPI.class.getDeclaredMethod("lookupOptions", String.class);
            lookup.setAccessible(true);
            return (Options) lookup.invoke(api, SunflowAPI.DEFAULT_OPTIONS);
        } catch (ReflectiveOperationException | RuntimeException e) {
            throw new IllegalStateException("cannot read the scene's options from this Sunflow build"
                    + " (SunflowAPI.lookupOptions missing): " + e, e);
        }
    }
}
