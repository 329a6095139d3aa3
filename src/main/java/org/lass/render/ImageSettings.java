package org.lass.render;

import java.io.Serializable;

import org.lass.scene.QuickShader;
import org.lass.scene.RenderOptions;

/**
 * The image a render makes, as Sunflow's command line sets it: every value null (or false) keeps
 * the scene's own. The render's log and progress settings travel here too.
 *
 * <p>One of four image types, each with its own role (a chain, not copies): this is what a job
 * <em>asks</em>, typed, immutable and serializable (it travels to Spark tasks);
 * {@link RenderOptions} is the same overrides as Sunflow's option map takes them, written into the
 * scene ({@link #toRenderOptions}; it sits in {@code scene}, below this package, so the loader and
 * the inspector can set options without a job, and it takes the extra Sunflow keys lass's sampler
 * reads); {@code scene.SceneSettings} is what the scene <em>will render with</em>, read back
 * from Sunflow's options after the scene's own {@code image} block and these overrides, with
 * Sunflow's defaults ({@code sampling.SunflowDefaults}) where neither sets a value; and
 * {@code sampling.SamplerSettings} is the sample grid those options make, with Sunflow's clamping.
 *
 * @param width image width in pixels, with {@code height} (both or neither)
 * @param aaMin coarsest anti-aliasing depth, with {@code aaMax} (both or neither)
 * @param threads render threads, 0 for one per core
 * @param sampler Sunflow's image sampler by name ({@code ipr} for progressive rendering)
 * @param bucketSize bucket size in pixels, with {@code bucketOrder} (both or neither)
 * @param lowPriority render threads at low priority (true), normal (false) or as the scene says (null)
 * @param pathGiSamples path-traced global illumination with this many samples, or null
 * @param quickShader one shader on every surface, or null; {@code quickAmbientOcclusion} its distance
 * @param verbosity Sunflow's log verbosity 0..4
 * @param buildOnly load and build the scene, render nothing
 */
public record ImageSettings(Integer width, Integer height, Integer aaMin, Integer aaMax, Integer threads, String sampler,
                            String filter, Float contrast, Integer samples, Integer bucketSize, String bucketOrder,
                            Boolean lowPriority, boolean showAntiAliasing, boolean noGlobalIllumination,
                            boolean noCaustics, Integer pathGiSamples, QuickShader quickShader,
                            float quickAmbientOcclusion, int verbosity, boolean progress, boolean buildOnly)
    implements Serializable {
    private static final long serialVersionUID = 1L;

    /** Sunflow's log verbosity when none is given: warnings. */
    public static final int DEFAULT_VERBOSITY = 2;
    /** Sunflow's most detailed log level. */
    public static final int MAX_VERBOSITY = 4;

    /** The scene's own settings, Sunflow's log at warnings. */
    public static final ImageSettings SCENE = new ImageSettings(null, null, null, null, null, null, null, null, null,
        null, null, null, false, false, false, null, null, 0, DEFAULT_VERBOSITY, false, false);

    public ImageSettings {
        if ((width == null) != (height == null) || (aaMin == null) != (aaMax == null)
            || (bucketSize == null) != (bucketOrder == null)) {
            throw new IllegalArgumentException("width and height, aaMin and aaMax, bucket size and order come in pairs");
        }
        if (noGlobalIllumination && pathGiSamples != null) {
            throw new UsageException("-nogi and -pathgi contradict each other");
        }
        if (verbosity < 0 || verbosity > MAX_VERBOSITY) {
            throw new UsageException("-v must be 0.." + MAX_VERBOSITY + ", got " + verbosity);
        }
        if (pathGiSamples != null && pathGiSamples < 1) {
            throw new UsageException("-pathgi needs at least 1 sample, got " + pathGiSamples);
        }
    }

    /** These settings at {@code w} x {@code h} pixels. */
    public ImageSettings withResolution(int w, int h) {
        return new ImageSettings(w, h, aaMin, aaMax, threads, sampler, filter, contrast, samples, bucketSize,
            bucketOrder, lowPriority, showAntiAliasing, noGlobalIllumination, noCaustics, pathGiSamples, quickShader,
            quickAmbientOcclusion, verbosity, progress, buildOnly);
    }

    /** These settings at anti-aliasing depths {@code min} to {@code max}. */
    public ImageSettings withAntiAliasing(int min, int max) {
        return new ImageSettings(width, height, min, max, threads, sampler, filter, contrast, samples, bucketSize,
            bucketOrder, lowPriority, showAntiAliasing, noGlobalIllumination, noCaustics, pathGiSamples, quickShader,
            quickAmbientOcclusion, verbosity, progress, buildOnly);
    }

    /** These settings with {@code n} render threads (0: one per core). */
    public ImageSettings withThreads(Integer n) {
        return new ImageSettings(width, height, aaMin, aaMax, n, sampler, filter, contrast, samples, bucketSize,
            bucketOrder, lowPriority, showAntiAliasing, noGlobalIllumination, noCaustics, pathGiSamples, quickShader,
            quickAmbientOcclusion, verbosity, progress, buildOnly);
    }

    /** These settings with Sunflow's image sampler {@code name} (null: the scene's). */
    public ImageSettings withSampler(String name) {
        return new ImageSettings(width, height, aaMin, aaMax, threads, name, filter, contrast, samples, bucketSize,
            bucketOrder, lowPriority, showAntiAliasing, noGlobalIllumination, noCaustics, pathGiSamples, quickShader,
            quickAmbientOcclusion, verbosity, progress, buildOnly);
    }

    /** These settings with the pixel filter {@code name}. */
    public ImageSettings withFilter(String name) {
        return new ImageSettings(width, height, aaMin, aaMax, threads, sampler, name, contrast, samples, bucketSize,
            bucketOrder, lowPriority, showAntiAliasing, noGlobalIllumination, noCaustics, pathGiSamples, quickShader,
            quickAmbientOcclusion, verbosity, progress, buildOnly);
    }

    /** These settings with buckets of {@code size} pixels in {@code order} ({@code -bucket}). */
    public ImageSettings withBucket(int size, String order) {
        return new ImageSettings(width, height, aaMin, aaMax, threads, sampler, filter, contrast, samples, size,
            order, lowPriority, showAntiAliasing, noGlobalIllumination, noCaustics, pathGiSamples, quickShader,
            quickAmbientOcclusion, verbosity, progress, buildOnly);
    }

    /** These settings with Sunflow's contrast threshold {@code c}. */
    public ImageSettings withContrast(Float c) {
        return new ImageSettings(width, height, aaMin, aaMax, threads, sampler, filter, c, samples, bucketSize,
            bucketOrder, lowPriority, showAntiAliasing, noGlobalIllumination, noCaustics, pathGiSamples, quickShader,
            quickAmbientOcclusion, verbosity, progress, buildOnly);
    }

    /** These settings with Sunflow's log at {@code level}. */
    public ImageSettings withVerbosity(int level) {
        return new ImageSettings(width, height, aaMin, aaMax, threads, sampler, filter, contrast, samples, bucketSize,
            bucketOrder, lowPriority, showAntiAliasing, noGlobalIllumination, noCaustics, pathGiSamples, quickShader,
            quickAmbientOcclusion, level, progress, buildOnly);
    }

    /** The overrides these settings ask for (not validated yet: {@link RenderOptions#validate}). */
    public RenderOptions toRenderOptions() {
        RenderOptions options = new RenderOptions();
        if (width != null) {
            options.resolution(width, height);
        }
        if (aaMin != null) {
            options.antiAliasing(aaMin, aaMax);
        }
        if (samples != null) {
            options.samples(samples);
        }
        if (contrast != null) {
            options.contrast(contrast);
        }
        if (filter != null) {
            options.filter(filter);
        }
        if (sampler != null) {
            options.sampler(sampler);
        }
        if (bucketSize != null) {
            options.bucket(bucketSize, bucketOrder);
        }
        if (threads != null) {
            options.threads(threads);
        }
        if (lowPriority != null) {
            options.parameter("threads.lowPriority", lowPriority);
        }
        if (showAntiAliasing) {
            options.parameter("aa.display", true);
        }
        options.noGlobalIllumination(noGlobalIllumination);
        if (pathGiSamples != null) {
            options.parameter("gi.engine", "path");
            options.parameter("gi.path.samples", pathGiSamples);
        }
        options.noCaustics(noCaustics);
        if (quickShader != null) {
            options.quickShader(quickShader, quickAmbientOcclusion);
        }
        return options;
    }
}
