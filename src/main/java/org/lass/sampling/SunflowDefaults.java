package org.lass.sampling;

/**
 * Sunflow's own defaults, the values its options take when neither the scene's {@code image} block
 * nor a flag sets them ({@code org.sunflow.core.Options} read with these fallbacks by Sunflow's
 * renderer and bucket sampler): the one place lass names them, for {@link SceneSettings#SUNFLOW_DEFAULTS}
 * and the flags' help texts. Constants, so an annotation's text can print them.
 */
public final class SunflowDefaults {
    /** Image width and height in pixels ({@code resolutionX}, {@code resolutionY}). */
    public static final int WIDTH = 640;
    public static final int HEIGHT = 480;
    /** Coarsest and finest anti-aliasing depth ({@code aa.min}, {@code aa.max}). */
    public static final int AA_MIN = 0;
    public static final int AA_MAX = 0;
    /** Rays per grid sample ({@code aa.samples}). */
    public static final int SAMPLES = 1;
    /** Contrast threshold of the adaptive refinement ({@code aa.contrast}). */
    public static final float CONTRAST = 0.1f;
    /** Jitter of sample positions ({@code aa.jitter}). */
    public static final boolean JITTER = false;
    /** Pixel filter ({@code filter}). */
    public static final String FILTER = "box";
    /** Image sampler ({@code sampler}). */
    public static final String SAMPLER = "bucket";
    /** Bucket size in pixels and bucket order ({@code bucket.size}, {@code bucket.order}). */
    public static final int BUCKET_SIZE = 32;
    public static final String BUCKET_ORDER = "hilbert";
    /** Render threads ({@code threads}): 0, one per core. */
    public static final int THREADS = 0;

    private SunflowDefaults() {
    }
}
