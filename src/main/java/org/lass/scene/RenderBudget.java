package org.lass.scene;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

import org.lass.grid.SampleGrid;
import org.lass.sampling.SamplerSettings;
import org.sunflow.PluginRegistry;
import org.sunflow.core.Filter;

/**
 * What a render will need before it starts: the scene's own settings checked against the limits the
 * command line enforces (a scene file can ask for any resolution), and an estimate of the memory the
 * image, the per-thread sample grids and any extra buffers take, compared with the heap. A render
 * that cannot fit stops at once with one line instead of an {@link OutOfMemoryError} later.
 *
 * <p>The estimate counts the large arrays only (scene geometry is not counted), so it is a lower
 * bound: a render it lets through can still run out of memory, which then also ends in one line.
 */
public final class RenderBudget {
    /** Captured pixels ({@link CapturingDisplay}: RGB and alpha floats). */
    static final int CAPTURE_BYTES_PER_PIXEL = 16;
    /** A grid point of Sunflow's bucket sampler (an {@code ImageSample} object and its colour). */
    static final int STOCK_BYTES_PER_POINT = 100;

    private final SceneSettings settings;
    private final List<String> names = new ArrayList<>();
    private final List<Long> sizes = new ArrayList<>();

    private RenderBudget(SceneSettings settings) {
        this.settings = settings;
    }

    /**
     * The budget of rendering {@code scene} as it is now set up.
     *
     * @param lassSampler whether lass's sampler renders (its grids and per-pixel counts)
     * @param output the image file to write, or null
     * @throws SceneException when the scene's resolution is outside 1..{@value RenderOptions#MAX_RESOLUTION}
     */
    public static RenderBudget of(LoadedScene scene, boolean lassSampler, Path output) {
        SceneSettings s = scene.settings();
        if (s.width() < 1 || s.height() < 1 || s.width() > RenderOptions.MAX_RESOLUTION
                || s.height() > RenderOptions.MAX_RESOLUTION) {
            throw new SceneException(scene.file() + ": resolution " + s.width() + "x" + s.height() + " is outside 1.."
                    + RenderOptions.MAX_RESOLUTION + " pixels a side");
        }
        RenderBudget budget = new RenderBudget(s);
        long pixels = budget.pixels();
        budget.add("image", pixels * CAPTURE_BYTES_PER_PIXEL);
        if (output != null) {
            budget.add("image writer", pixels * writerBytesPerPixel(output));
        }
        long points = budget.gridPointsPerThread();
        budget.add("sample grids", budget.threads() * points * (lassSampler ? SampleGrid.BYTES_PER_POINT : STOCK_BYTES_PER_POINT));
        if (lassSampler) {
            budget.add("samples per pixel", pixels * Integer.BYTES);
        }
        return budget;
    }

    /** Bytes per pixel Sunflow's writer for the file's format holds until the image is closed. */
    static int writerBytesPerPixel(Path output) {
        String name = output.getFileName() == null ? "" : output.getFileName().toString().toLowerCase(Locale.ROOT);
        if (name.endsWith(".exr")) {
            // Sunflow writes EXR tile by tile; lass keeps the tiles until the image ends, so that no file
            // exists during the render (LateFileDisplay): a Color (24 bytes), its reference and an alpha.
            return 32;
        }
        if (name.endsWith(".igi")) {
            return 12;
        }
        return 4; // png, tga, hdr: one packed int (or 4 bytes) per pixel
    }

    /** Adds a part of the estimate. */
    public RenderBudget add(String what, long bytes) {
        names.add(what);
        sizes.add(Math.max(0, bytes));
        return this;
    }

    public SceneSettings settings() {
        return settings;
    }

    public long pixels() {
        return (long) settings.width() * settings.height();
    }

    /** Render threads (0 in the settings means one per core). */
    public int threads() {
        return settings.threads() > 0 ? settings.threads() : Runtime.getRuntime().availableProcessors();
    }

    /** Pixels of the largest bucket (Sunflow clamps the bucket size to 16..512; the image may be smaller). */
    public long bucketPixels() {
        int bucket = SamplerSettings.clampBucketSize(settings.bucketSize());
        return (long) Math.min(bucket, settings.width()) * Math.min(bucket, settings.height());
    }

    /** Grid points of one bucket at the finest depth, filter border included. */
    long gridPointsPerThread() {
        int bucket = SamplerSettings.clampBucketSize(settings.bucketSize());
        int depth = Math.max(0, Math.min(RenderOptions.MAX_AA_DEPTH, settings.aaMax()));
        long subpixels = 1L << depth;
        long border = (long) Math.ceil(subpixels * Math.max(0, filterSize(settings.filter()) / 2 - 0.5));
        long w = Math.min(bucket, settings.width()) * subpixels + 2 * border + 2;
        long h = Math.min(bucket, settings.height()) * subpixels + 2 * border + 2;
        return w * h;
    }

    private static float filterSize(String name) {
        try {
            Filter filter = name == null ? null : PluginRegistry.filterPlugins.createObject(name);
            return filter == null ? 1 : filter.getSize();
        } catch (RuntimeException e) {
            return 4;
        }
    }

    /** Nodes of one pixel at {@code aa min max} that a training pass labels (levels min..max-1). */
    public double nodesPerPixel() {
        int min = Math.max(RenderOptions.MIN_AA_DEPTH, settings.aaMin());
        int max = Math.min(RenderOptions.MAX_AA_DEPTH, settings.aaMax());
        double nodes = 0;
        for (int level = min; level < max; level++) {
            nodes += Math.pow(4, level);
        }
        return nodes;
    }

    public long total() {
        long total = 0;
        for (long size : sizes) {
            total += size;
        }
        return total;
    }

    /**
     * Throws when the estimate exceeds the heap Java may use.
     *
     * @throws SceneException giving the estimate, its largest parts, the heap and how to raise it
     */
    public void check() {
        long heap = Runtime.getRuntime().maxMemory();
        long total = total();
        if (total <= heap) {
            return;
        }
        List<String> parts = new ArrayList<>();
        for (int i = 0; i < names.size(); i++) {
            if (sizes.get(i) >= total / 20) {
                parts.add(names.get(i) + " " + bytesText(sizes.get(i)));
            }
        }
        throw new SceneException("rendering " + settings.width() + "x" + settings.height() + " at aa " + settings.aaMin()
                + " " + settings.aaMax() + " needs about " + bytesText(total) + " of memory (" + String.join(", ", parts)
                + "), more than the " + heapText() + " heap: render smaller or raise it, e.g. LASS_JAVA_OPTS=-Xmx"
                + suggestedHeap(total));
    }

    /** The maximum heap of this JVM, e.g. "2.0 GB". */
    public static String heapText() {
        return bytesText(Runtime.getRuntime().maxMemory());
    }

    /** A heap size for {@code -Xmx} that holds {@code bytes} with room for the rest: "3g", "640m". */
    public static String suggestedHeap(long bytes) {
        long wanted = (long) (bytes * 1.25) + (256L << 20);
        long gigabytes = (wanted + (1L << 30) - 1) >> 30;
        return gigabytes + "g";
    }

    static String bytesText(long bytes) {
        if (bytes >= 1L << 40) {
            return String.format(Locale.ROOT, "%.1f TB", bytes / (double) (1L << 40));
        }
        if (bytes >= 1L << 30) {
            return String.format(Locale.ROOT, "%.1f GB", bytes / (double) (1L << 30));
        }
        return String.format(Locale.ROOT, "%d MB", (bytes + (1L << 19)) >> 20);
    }
}
