package org.lass.sampling;

import org.sunflow.PluginRegistry;
import org.sunflow.core.Filter;
import org.sunflow.core.Options;

/**
 * The sample grid of a render, read from Sunflow's options with the same keys, defaults and
 * clamping as Sunflow's bucket sampler, so that both lay samples out identically.
 */
public final class SamplerSettings {
    public final int imageWidth;
    public final int imageHeight;
    public final int bucketSize;
    public final String bucketOrder;
    public final int minDepth;
    public final int maxDepth;
    /** Rays per grid sample ({@code aa.samples}). */
    public final int samplesPerPoint;
    public final float contrast;
    public final boolean jitter;
    public final String filterName;
    public final Filter filter;
    /** Subpixels per pixel side at full depth. */
    public final int subpixelsPerPixel;
    /** Side of the finest node, in subpixels. */
    public final int minStep;
    /** Side of the coarsest node, in subpixels. */
    public final int maxStep;
    public final boolean useJitter;
    /** Contrast threshold of the coarsest level. */
    public final float topThreshold;
    /** Half the filter's width, in pixels. */
    public final float filterHalfSize;
    /** Filter border, in subpixels. */
    public final int filterBorder;
    public final int sigmaOrder;
    public final int sigmaLength;
    /**
     * Whether a point traced after it was filled keeps the fill's coverage, as Sunflow's bucket
     * sampler does with several rays per point: its alpha becomes (filled alpha + hits) / rays,
     * above 1 on a covered point, and Sunflow's writers divide the colour by it, so such pixels
     * come out darker. Only a render that must equal Sunflow's byte for byte (the contrast policy
     * alone) keeps it; everywhere else a traced point is hits / rays, whatever was there before.
     */
    public final boolean sunflowCoverage;

    /** The grid of a lass render: a traced point's coverage is its own ({@link #sunflowCoverage} off). */
    public SamplerSettings(Options options, int imageWidth, int imageHeight) {
        this(options, imageWidth, imageHeight, false);
    }

    public SamplerSettings(Options options, int imageWidth, int imageHeight, boolean sunflowCoverage) {
        this.sunflowCoverage = sunflowCoverage;
        this.imageWidth = imageWidth;
        this.imageHeight = imageHeight;
        bucketSize = clampBucketSize(options.getInt("bucket.size", SunflowDefaults.BUCKET_SIZE));
        bucketOrder = options.getString("bucket.order", SunflowDefaults.BUCKET_ORDER);
        minDepth = clamp(options.getInt("aa.min", SunflowDefaults.AA_MIN), -4, 5);
        maxDepth = clamp(options.getInt("aa.max", SunflowDefaults.AA_MAX), minDepth, 5);
        samplesPerPoint = clamp(options.getInt("aa.samples", SunflowDefaults.SAMPLES), 1, 256);
        jitter = options.getBoolean("aa.jitter", SunflowDefaults.JITTER);
        float c = options.getFloat("aa.contrast", SunflowDefaults.CONTRAST);
        contrast = c < 0 ? 0 : (c > 1 ? 1 : c);
        subpixelsPerPixel = maxDepth > 0 ? 1 << maxDepth : 1;
        minStep = maxDepth >= 0 ? 1 : 1 << -maxDepth;
        if (minDepth == maxDepth) {
            maxStep = minStep;
        } else {
            // As Sunflow computes it: for aa.min > 0 the coarsest side is 2^aa.min subpixels (not
            // 2^(max - min)), so "aa 1 3" starts at quarter-pixel nodes. Kept for identical output.
            maxStep = minDepth > 0 ? 1 << minDepth : subpixelsPerPixel << -minDepth;
        }
        useJitter = jitter && maxDepth > 0;
        topThreshold = contrast * (float) Math.pow(2.0, minDepth);
        filterName = options.getString("filter", SunflowDefaults.FILTER);
        filter = PluginRegistry.filterPlugins.createObject(filterName);
        if (filter == null) {
            throw new IllegalArgumentException("unknown filter '" + filterName + "'; known filters: "
                + String.join(", ", PluginNames.of(PluginRegistry.filterPlugins)));
        }
        filterHalfSize = filter.getSize() * 0.5f;
        filterBorder = (int) Math.ceil(subpixelsPerPixel * (filterHalfSize - 0.5f));
        sigmaOrder = Math.min(15, Math.max(0, maxDepth) + 13);
        sigmaLength = 1 << sigmaOrder;
    }

    /** Level of a node of the given side: 0 is one pixel, each refinement adds one. */
    public int levelOf(int step) {
        return Math.max(0, maxDepth) - Integer.numberOfTrailingZeros(step);
    }

    /** Number of levels at which nodes are decided (from the coarsest down to one above the finest). */
    public int decisionLevels() {
        return Integer.numberOfTrailingZeros(maxStep) - Integer.numberOfTrailingZeros(minStep);
    }

    /** The bucket size the sampler uses for a requested {@code bucket.size} (Sunflow's clamp to [16, 512]). */
    public static int clampBucketSize(int requested) {
        return clamp(requested, 16, 512);
    }

    private static int clamp(int v, int lo, int hi) {
        return Math.max(lo, Math.min(hi, v));
    }

    @Override
    public String toString() {
        return "SamplerSettings(" + imageWidth + "x" + imageHeight + ", aa=" + minDepth + ".." + maxDepth
            + ", samples=" + samplesPerPoint + ", filter=" + filterName + ", jitter=" + useJitter
            + ", bucket=" + bucketSize + " " + bucketOrder + (sunflowCoverage ? ", Sunflow's coverage" : "") + ")";
    }
}
