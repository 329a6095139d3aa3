package org.lass.cli;

import java.nio.file.Path;

import org.lass.flags.ImageFlags;
import org.lass.render.ImageSettings;
import org.lass.render.UsageException;
import org.lass.scene.QuickShader;
import org.lass.scene.RenderOptions;
import org.lass.sampling.SunflowDefaults;

import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * The flags of {@code lass render}: Sunflow's own command-line flags with the same names and
 * meanings, plus a few of lass's. The image flags the preview takes too are {@link ImageFlags},
 * mixed in here; {@link #samplerName()} is the one place that decides which image sampler renders.
 */
public final class RenderFlags {
    /** Scene-default marker used in help texts. */
    static final String SCENE_DEFAULT = ImageFlags.SCENE_DEFAULT;

    @Parameters(index = "0", paramLabel = "SCENE", description = "Scene file: .sc, .sca, .scb or .java.")
    Path scene;

    @Option(names = "-o", paramLabel = "FILE",
            description = "Write the image to FILE (.png, .hdr, .exr, .tga, .igi), atomically. Default: no file.")
    Path output;

    /** -aa, -resolution, -threads and -v, shared with the preview. */
    @Mixin
    ImageFlags image = new ImageFlags();

    @Option(names = "-sampler", paramLabel = "NAME",
            description = "Image sampler (bucket, ipr, fast, multipass...). " + SCENE_DEFAULT + " (Sunflow: "
                    + SunflowDefaults.SAMPLER + ").")
    String sampler;

    @Option(names = "-ipr", description = "Progressive rendering: the same as -sampler ipr. Default: ${DEFAULT-VALUE}.")
    boolean ipr;

    @Option(names = "-filter", paramLabel = "NAME",
            description = "Pixel filter (box, gaussian, mitchell, triangle, catmull-rom, blackman-harris, sinc, lanczos,"
                    + " bspline). " + SCENE_DEFAULT + " (Sunflow: " + SunflowDefaults.FILTER + ").")
    String filter;

    @Option(names = "-contrast", paramLabel = "C",
            description = "Contrast threshold of adaptive refinement (aa.contrast). " + SCENE_DEFAULT + " (Sunflow: "
                    + SunflowDefaults.CONTRAST + ").")
    Float contrast;

    @Option(names = "-samples", paramLabel = "N",
            description = "Samples per subpixel for depth of field, motion blur and area effects (aa.samples). "
                    + SCENE_DEFAULT + " (Sunflow: " + SunflowDefaults.SAMPLES + ").")
    Integer samples;

    @Option(names = "-bucket", arity = "2", paramLabel = "N ORDER", hideParamSyntax = true,
            description = "Bucket size in pixels and bucket order (hilbert, spiral, column, row, diagonal, random;"
                    + " prefix 'inverse' to reverse). " + SCENE_DEFAULT + " (Sunflow: " + SunflowDefaults.BUCKET_SIZE
                    + " " + SunflowDefaults.BUCKET_ORDER + ").")
    String[] bucket;

    @Option(names = "-nogui", description = "Accepted for Sunflow compatibility and ignored: a render opens no window unless --preview is given. Default: ${DEFAULT-VALUE}.")
    boolean noGui;

    @Option(names = "-hipri", description = "Render threads at normal priority. Default: ${DEFAULT-VALUE} (low priority).")
    boolean highPriority;

    @Option(names = "-lopri", description = "Render threads at low priority (Sunflow's default). Default: ${DEFAULT-VALUE}.")
    boolean lowPriority;

    @Option(names = "-showaa", description = "Show the anti-aliasing depth reached per pixel instead of the image."
            + " Default: ${DEFAULT-VALUE}.")
    boolean showAntiAliasing;

    @Option(names = "-nogi", description = "Turn off the scene's global illumination. Default: ${DEFAULT-VALUE}.")
    boolean noGlobalIllumination;

    @Option(names = "-nocaustics", description = "Turn off the scene's caustics. Default: ${DEFAULT-VALUE}.")
    boolean noCaustics;

    @Option(names = "-pathgi", paramLabel = "N", description = "Path-traced global illumination with N samples."
            + " Default: off.")
    Integer pathGiSamples;

    @Option(names = "-quick_gray", description = "Plain gray diffuse shader on every surface. Default: ${DEFAULT-VALUE}.")
    boolean quickGray;

    @Option(names = "-quick_normals", description = "Surface normals shown as colours. Default: ${DEFAULT-VALUE}.")
    boolean quickNormals;

    @Option(names = "-quick_uvs", description = "Surface (u, v) shown as colours. Default: ${DEFAULT-VALUE}.")
    boolean quickUvs;

    @Option(names = "-quick_id", description = "One colour per instance. Default: ${DEFAULT-VALUE}.")
    boolean quickId;

    @Option(names = "-quick_prims", description = "One colour per primitive. Default: ${DEFAULT-VALUE}.")
    boolean quickPrims;

    @Option(names = "-quick_wire", description = "Wireframe shader. Default: ${DEFAULT-VALUE}.")
    boolean quickWire;

    @Option(names = "-quick_ambocc", paramLabel = "D",
            description = "Ambient occlusion on every surface, maximum distance D. Default: off.")
    Float quickAmbientOcclusion;

    @Option(names = "-anim", arity = "2", paramLabel = "START END", hideParamSyntax = true,
            description = "Render frames START to END of an animated .java scene (its build() reads currentFrame()),"
                    + " one image per frame: the # in -o's file name becomes the frame number, 4 digits"
                    + " (e.g. -o frame.#.png). Default: one frame, " + org.lass.scene.SceneLoader.DEFAULT_FRAME + ".")
    int[] anim;

    @Option(names = "-buildonly", description = "Load and build the scene, do not render. Default: ${DEFAULT-VALUE}.")
    boolean buildOnly;

    @Option(names = "-progress", description = "Show a progress bar on standard error even when it is not a terminal."
            + " Default: ${DEFAULT-VALUE} (shown on terminals only).")
    boolean progress;

    /**
     * The image sampler to render with: {@code -ipr} means {@code ipr}, else {@code -sampler},
     * else null (the scene's own). lass's sampler policies will plug in here.
     */
    String samplerName() {
        if (ipr && sampler != null && !sampler.equals("ipr")) {
            throw new UsageException("-ipr and -sampler " + sampler + " contradict each other");
        }
        return ipr ? "ipr" : sampler;
    }

    /** The overrides these flags ask for (not validated yet); a repeated flag's last value wins, as in Sunflow. */
    RenderOptions toRenderOptions() {
        return toImageSettings().toRenderOptions();
    }

    /** The image settings these flags ask for; a repeated flag's last value wins, as in Sunflow. */
    ImageSettings toImageSettings() {
        int[] size = image.size();
        int[] depths = image.depths();
        Integer width = size == null ? null : size[0];
        Integer height = size == null ? null : size[1];
        Integer aaMin = depths == null ? null : depths[0];
        Integer aaMax = depths == null ? null : depths[1];
        String samplerName = samplerName();
        Integer bucketSize = bucket == null ? null : parseBucketSize(bucket[bucket.length - 2]);
        String bucketOrder = bucket == null ? null : bucket[bucket.length - 1];
        if (highPriority && lowPriority) {
            throw new UsageException("-hipri and -lopri contradict each other");
        }
        Boolean low = highPriority || lowPriority ? !highPriority : null;
        QuickShader quick = quickShader();
        return new ImageSettings(width, height, aaMin, aaMax, image.threads, samplerName, filter, contrast, samples, bucketSize,
            bucketOrder, low, showAntiAliasing, noGlobalIllumination, noCaustics, pathGiSamples, quick,
            quickAmbientOcclusion == null ? 0 : quickAmbientOcclusion, image.verbosity, progress, buildOnly);
    }

    private QuickShader quickShader() {
        QuickShader chosen = null;
        int count = 0;
        boolean[] set = {quickGray, quickNormals, quickUvs, quickId, quickPrims, quickWire, quickAmbientOcclusion != null};
        QuickShader[] shaders = {QuickShader.GRAY, QuickShader.NORMALS, QuickShader.UVS, QuickShader.INSTANCE_ID,
            QuickShader.PRIMITIVE_ID, QuickShader.WIREFRAME, QuickShader.AMBIENT_OCCLUSION};
        for (int i = 0; i < set.length; i++) {
            if (set[i]) {
                chosen = shaders[i];
                count++;
            }
        }
        if (count > 1) {
            throw new UsageException("use at most one -quick_* shader");
        }
        return chosen;
    }

    private static int parseBucketSize(String text) {
        try {
            return Integer.parseInt(text);
        } catch (NumberFormatException e) {
            throw new UsageException("-bucket: size must be a whole number of pixels, got \"" + text + "\"");
        }
    }
}
