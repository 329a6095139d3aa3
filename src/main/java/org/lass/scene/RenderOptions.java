package org.lass.scene;

import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.sunflow.SunflowAPI;

/**
 * Overrides of a scene's render settings, as Sunflow's command line makes them. A {@code null}
 * field keeps the scene's own value. {@link #validate()} checks every value once and throws a
 * {@link RenderOptionException} naming the bad one; {@link #applyTo(SunflowAPI)} sets them.
 *
 * <p>The writer of Sunflow's option map, not a second settings record: a job's image settings
 * ({@code render.ImageSettings}, in a package above this one) become one of these to reach the
 * scene, and code below {@code render} (the loader's tests, the pixel inspector, lass's sampler
 * keys through {@link #parameter}) sets options with it directly. What the scene then renders with
 * is {@link SceneSettings}.
 */
public final class RenderOptions {
    /** Largest accepted image side in pixels. */
    public static final int MAX_RESOLUTION = 16384;
    /** Sunflow's range of anti-aliasing depths. */
    public static final int MIN_AA_DEPTH = -4;
    public static final int MAX_AA_DEPTH = 5;

    /** Name of the shader lass creates for a quick-shader override. */
    static final String OVERRIDE_SHADER_NAME = "lass_override";

    private Integer resolutionX;
    private Integer resolutionY;
    private Integer aaMin;
    private Integer aaMax;
    private Integer samples;
    private Float contrast;
    private Boolean jitter;
    private String filter;
    private String sampler;
    private Integer bucketSize;
    private String bucketOrder;
    private Integer threads;
    private QuickShader quickShader;
    private float ambientOcclusionDistance;
    private boolean noGlobalIllumination;
    private boolean noCaustics;
    private final Map<String, Object> extraParameters = new LinkedHashMap<>();

    public RenderOptions resolution(int width, int height) {
        this.resolutionX = width;
        this.resolutionY = height;
        return this;
    }

    /** Anti-aliasing depths: {@code min} coarsest, {@code max} finest ({@code aa.min}, {@code aa.max}). */
    public RenderOptions antiAliasing(int min, int max) {
        this.aaMin = min;
        this.aaMax = max;
        return this;
    }

    /** Samples per sub-pixel for lens, motion and area effects ({@code aa.samples}). */
    public RenderOptions samples(int count) {
        this.samples = count;
        return this;
    }

    /** Contrast threshold of the adaptive refinement ({@code aa.contrast}). */
    public RenderOptions contrast(float threshold) {
        this.contrast = threshold;
        return this;
    }

    /** Jitter of sample positions ({@code aa.jitter}). */
    public RenderOptions jitter(boolean enabled) {
        this.jitter = enabled;
        return this;
    }

    /** Pixel filter name ({@code filter}); see {@link SunflowPlugins#filterNames()}. */
    public RenderOptions filter(String name) {
        this.filter = name;
        return this;
    }

    /** Image sampler name ({@code sampler}); see {@link SunflowPlugins#samplerNames()}. */
    public RenderOptions sampler(String name) {
        this.sampler = name;
        return this;
    }

    /** Bucket size in pixels and bucket order ({@code bucket.size}, {@code bucket.order}). */
    public RenderOptions bucket(int size, String order) {
        this.bucketSize = size;
        this.bucketOrder = order;
        return this;
    }

    /** Render threads; 0 means one per core ({@code threads}). */
    public RenderOptions threads(int count) {
        this.threads = count;
        return this;
    }

    /** One shader for every surface; {@code distance} is used by ambient occlusion only. */
    public RenderOptions quickShader(QuickShader shader, float distance) {
        this.quickShader = shader;
        this.ambientOcclusionDistance = distance;
        return this;
    }

    /** Turns off the scene's global illumination engine ({@code gi.engine none}). */
    public RenderOptions noGlobalIllumination(boolean off) {
        this.noGlobalIllumination = off;
        return this;
    }

    /** Turns off the scene's caustics engine ({@code caustics none}). */
    public RenderOptions noCaustics(boolean off) {
        this.noCaustics = off;
        return this;
    }

    /**
     * Any further Sunflow option (Integer, Float, Boolean or String value), for samplers lass
     * adds; set after the standard ones.
     */
    public RenderOptions parameter(String name, Object value) {
        if (!(value instanceof Integer || value instanceof Float || value instanceof Boolean
                || value instanceof String)) {
            throw new RenderOptionException("option " + name + ": unsupported value type "
                    + (value == null ? "null" : value.getClass().getSimpleName()));
        }
        extraParameters.put(name, value);
        return this;
    }

    public Integer resolutionX() {
        return resolutionX;
    }

    public Integer resolutionY() {
        return resolutionY;
    }

    public Integer aaMin() {
        return aaMin;
    }

    public Integer aaMax() {
        return aaMax;
    }

    public Integer samples() {
        return samples;
    }

    public Float contrast() {
        return contrast;
    }

    public String filter() {
        return filter;
    }

    public String sampler() {
        return sampler;
    }

    public Integer bucketSize() {
        return bucketSize;
    }

    public String bucketOrder() {
        return bucketOrder;
    }

    public Integer threads() {
        return threads;
    }

    public QuickShader quickShader() {
        return quickShader;
    }

    public boolean noGlobalIllumination() {
        return noGlobalIllumination;
    }

    public boolean noCaustics() {
        return noCaustics;
    }

    public Map<String, Object> extraParameters() {
        return Collections.unmodifiableMap(extraParameters);
    }

    /** Checks every set value; throws {@link RenderOptionException} naming the first bad one. */
    public RenderOptions validate() {
        if (resolutionX != null) {
            checkSide("width", resolutionX);
            checkSide("height", resolutionY);
        }
        if (aaMin != null) {
            if (aaMin < MIN_AA_DEPTH || aaMax > MAX_AA_DEPTH || aaMin > aaMax) {
                throw new RenderOptionException("anti-aliasing depths must satisfy " + MIN_AA_DEPTH
                        + " <= min <= max <= " + MAX_AA_DEPTH + ", got " + aaMin + " " + aaMax);
            }
        }
        if (samples != null && samples < 1) {
            throw new RenderOptionException("samples must be at least 1, got " + samples);
        }
        if (contrast != null && (!Float.isFinite(contrast) || contrast < 0)) {
            throw new RenderOptionException("contrast must be a finite number >= 0, got " + contrast);
        }
        if (threads != null && threads < 0) {
            throw new RenderOptionException("threads must be >= 0 (0: one per core), got " + threads);
        }
        if (bucketSize != null && bucketSize < 1) {
            throw new RenderOptionException("bucket size must be at least 1 pixel, got " + bucketSize);
        }
        checkName("sampler", sampler, SunflowPlugins.samplerNames());
        checkName("filter", filter, SunflowPlugins.filterNames());
        checkName("bucket order", bucketOrder == null ? null : bucketOrder.replaceFirst("^(inverse|invert|reverse)\\s*", ""),
                SunflowPlugins.bucketOrderNames());
        if (quickShader == QuickShader.AMBIENT_OCCLUSION
                && (!Float.isFinite(ambientOcclusionDistance) || ambientOcclusionDistance <= 0)) {
            throw new RenderOptionException("ambient occlusion distance must be > 0, got "
                    + ambientOcclusionDistance);
        }
        return this;
    }

    private static void checkSide(String side, int pixels) {
        if (pixels < 1 || pixels > MAX_RESOLUTION) {
            throw new RenderOptionException("image " + side + " must be 1.." + MAX_RESOLUTION
                    + " pixels, got " + pixels);
        }
    }

    private static void checkName(String what, String name, List<String> valid) {
        if (name != null && !valid.contains(name)) {
            throw new RenderOptionException("unknown " + what + " \"" + name + "\"; valid: "
                    + String.join(", ", valid));
        }
    }

    /** Validates, then sets the overrides on the scene's options. */
    public void applyTo(SunflowAPI api) {
        validate();
        if (resolutionX != null) {
            api.parameter("resolutionX", resolutionX);
            api.parameter("resolutionY", resolutionY);
        }
        if (aaMin != null) {
            api.parameter("aa.min", aaMin);
            api.parameter("aa.max", aaMax);
        }
        if (samples != null) {
            api.parameter("aa.samples", samples);
        }
        if (contrast != null) {
            api.parameter("aa.contrast", contrast.floatValue());
        }
        if (jitter != null) {
            api.parameter("aa.jitter", jitter.booleanValue());
        }
        if (filter != null) {
            api.parameter("filter", filter);
        }
        if (sampler != null) {
            api.parameter("sampler", sampler);
        }
        if (bucketSize != null) {
            api.parameter("bucket.size", bucketSize);
        }
        if (bucketOrder != null) {
            api.parameter("bucket.order", bucketOrder);
        }
        if (threads != null) {
            api.parameter("threads", threads);
        }
        if (noGlobalIllumination) {
            api.parameter("gi.engine", "none");
        }
        if (noCaustics) {
            api.parameter("caustics", "none");
        }
        extraParameters.forEach((name, value) -> {
            if (value instanceof Integer i) {
                api.parameter(name, i.intValue());
            } else if (value instanceof Float f) {
                api.parameter(name, f.floatValue());
            } else if (value instanceof Boolean b) {
                api.parameter(name, b.booleanValue());
            } else {
                api.parameter(name, (String) value);
            }
        });
        api.options(SunflowAPI.DEFAULT_OPTIONS);
        if (quickShader != null) {
            if (quickShader == QuickShader.AMBIENT_OCCLUSION) {
                api.parameter("maxdist", ambientOcclusionDistance);
            }
            api.shader(OVERRIDE_SHADER_NAME, quickShader.sunflowShader());
            api.parameter("override.shader", OVERRIDE_SHADER_NAME);
            api.parameter("override.photons", true);
            api.options(SunflowAPI.DEFAULT_OPTIONS);
        }
    }
}
