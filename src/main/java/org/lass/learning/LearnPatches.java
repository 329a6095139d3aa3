package org.lass.learning;

import java.util.ArrayList;
import java.util.List;
import org.lass.grid.SampleGrid;
import org.lass.sampling.BucketGeometry;
import org.lass.sampling.Patch;
import org.lass.sampling.SamplerSettings;

/**
 * Where a render that learns ({@link LearnPlan}) traces full depth: small square patches of
 * pixels spread over the image, not whole buckets. Each bucket is split into cells (2x2 for the
 * usual 32-pixel bucket); a rank-1 lattice over all the image's cells ({@link LearnBuckets#select})
 * picks the cells, and each picked cell holds one patch at a position hashed from the cell, so the
 * patches are a stratified sample of the image whose layout depends on the image and grid
 * settings alone (not on the thread count, the scene or the time).
 *
 * <p>A patch's grid is a piece of its bucket's grid, aligned to the bucket's coarsest nodes: its
 * node window covers the patch's pixels and their filter footprint at full depth, and a margin of
 * two coarse steps of coarse samples around it gives the window's nodes the context features the
 * bucket would compute. Every patch lies inside one bucket, so that bucket reuses its samples.
 */
public final class LearnPatches {
    /** A patch's side in pixels. */
    public static final int SIDE = 8;
    /** Share of the image's pixels in patches by default. */
    public static final double DEFAULT_SHARE = 0.03;
    /** Fewest patches by default (half train, half set the cutoff), while the image has the cells. */
    public static final int MIN_PATCHES = 32;
    /** Most patches by default: 48 to train on (about 20,000 nodes at aa 0 2) and 48 to match on. */
    public static final int MAX_PATCHES = 96;

    private LearnPatches() {
    }

    /**
     * Most patches a learning may grow to for the match's aim ({@link Learner#aimPatches}): every
     * patch's samples stay in memory until its bucket renders, and the held-out ones' grids until
     * the match, about 200 kB a grid at aa 0 2.
     */
    public static final int MAX_AIMED_PATCHES = 512;
    /** Most bytes of patch grids (one per patch, {@link SampleGrid#BYTES_PER_POINT} a point) grown patches may take. */
    static final long AIMED_PATCH_BYTES = 128L << 20;

    /**
     * The most patches a learning on this grid may grow to for its match's aim: {@link
     * #MAX_AIMED_PATCHES}, fewer when their grids would pass {@link #AIMED_PATCH_BYTES} (finer
     * grids), never fewer than {@code patches}.
     */
    public static int aimedCap(SamplerSettings s, int patches) {
        long side = gridSide(s);
        long bytes = side * side * SampleGrid.BYTES_PER_POINT;
        return (int) Math.max(patches, Math.min(MAX_AIMED_PATCHES, AIMED_PATCH_BYTES / Math.max(1, bytes)));
    }

    /**
     * The patches of a learning that may grow to {@code cap}: the {@code planned} ones first, in
     * their order (the same as without growth), then the spread order of the lattice of {@code
     * cap}, less those already taken.
     */
    public static List<Patch> grownOrder(SamplerSettings s, List<Patch> planned, int cap) {
        if (cap <= planned.size()) {
            return planned;
        }
        java.util.Set<Patch> taken = new java.util.HashSet<>(planned);
        List<Patch> all = new ArrayList<>(planned);
        for (Patch p : spreadOrder(choose(s, cap))) {
            if (taken.add(p)) {
                all.add(p);
            }
        }
        return all;
    }

    /**
     * The first {@code traced} of a learning's {@code requested} patches in spread order: those a
     * render that learned traced, which a render of its buckets without the learning traces again
     * ({@code RenderSession.reusePatches}).
     */
    public static List<Patch> traced(SamplerSettings s, int requested, int traced) {
        List<Patch> all = spreadOrder(choose(s, requested));
        return all.subList(0, Math.min(traced, all.size()));
    }

    /** The default number of patches for an image: {@link #DEFAULT_SHARE} of its pixels, within the bounds (about). */
    public static int defaultCount(int width, int height) {
        return (int) Math.max(MIN_PATCHES, Math.min(MAX_PATCHES, count(width, height, DEFAULT_SHARE)));
    }

    /** Patches covering about {@code share} of a {@code width} x {@code height} image's pixels (at least 2). */
    public static int count(int width, int height, double share) {
        LearnBuckets.requireShare(share);
        return (int) Math.max(2, Math.round(share * width * (double) height / (SIDE * SIDE)));
    }

    /**
     * The patches of an image, about {@code count} of them, in row-major order of their cells: the
     * lattice's share is taken of the cells that can hold a patch (a bucket narrower than a patch
     * and its margins holds none), so the count holds on images whose last buckets are thin.
     */
    public static List<Patch> choose(SamplerSettings s, int count) {
        if (count < 1) {
            throw new IllegalArgumentException("at least one learning patch, got " + count);
        }
        int size = s.bucketSize;
        int bucketsX = (s.imageWidth + size - 1) / size;
        int bucketsY = (s.imageHeight + size - 1) / size;
        int perBucket = size >= 2 * (SIDE + 2 * marginPixels(s)) ? 2 : 1;
        int cell = size / perBucket;
        int cellsX = bucketsX * perBucket;
        int cellsY = bucketsY * perBucket;
        Patch[] candidates = new Patch[cellsX * cellsY];
        int eligible = 0;
        for (int cy = 0; cy < cellsY; cy++) {
            for (int cx = 0; cx < cellsX; cx++) {
                Patch p = inCell(s, cx / perBucket, cy / perBucket, cx % perBucket * cell, cy % perBucket * cell, cell,
                    cx + (long) cy * cellsX);
                candidates[cx + cy * cellsX] = p;
                eligible += p != null ? 1 : 0;
            }
        }
        boolean[] picked = null;
        if (count < eligible) {
            picked = LearnBuckets.select(cellsX, cellsY, count / (double) eligible);
        }
        List<Patch> patches = new ArrayList<>();
        for (int c = 0; c < candidates.length; c++) {
            if (candidates[c] != null && (picked == null || picked[c])) {
                patches.add(candidates[c]);
            }
        }
        return patches;
    }

    /**
     * The patches in van der Corput order of their index (0, n/2, n/4, 3n/4, ...): every prefix is
     * spread over the whole image, so a probe of the first few, or a budget of the first N,
     * samples all of it, and the even and odd positions of a prefix each do too.
     */
    public static List<Patch> spreadOrder(List<Patch> patches) {
        int n = patches.size();
        int bits = 0;
        while ((1 << bits) < n) {
            bits++;
        }
        List<Patch> ordered = new ArrayList<>(n);
        for (int k = 0; k < (1 << bits); k++) {
            int r = bits == 0 ? 0 : Integer.reverse(k) >>> (32 - bits);
            if (r < n) {
                ordered.add(patches.get(r));
            }
        }
        return ordered;
    }

    /** Whole pixels between a patch and its bucket's edge, so the patch's margin stays inside the bucket's grid. */
    private static int marginPixels(SamplerSettings s) {
        return (2 * s.maxStep + s.subpixelsPerPixel - 1) / s.subpixelsPerPixel;
    }

    /** The patch of the cell at (cellX, cellY) pixels inside bucket (bx, by), or null when none fits there. */
    private static Patch inCell(SamplerSettings s, int bx, int by, int cellX, int cellY, int cell, long cellIndex) {
        int size = s.bucketSize;
        int bx0 = bx * size;
        int by0 = by * size;
        int bw = Math.min(size, s.imageWidth - bx0);
        int bh = Math.min(size, s.imageHeight - by0);
        long h = mix(cellIndex);
        int ox = offset(s, bw, cellX, cell, (int) (h & 0xffff));
        int oy = offset(s, bh, cellY, cell, (int) ((h >>> 16) & 0xffff));
        if (ox < 0 || oy < 0) {
            return null;
        }
        int sps = s.subpixelsPerPixel;
        int fb = s.filterBorder;
        int m = 2 * s.maxStep;
        int window = roundUp(SIDE * sps + 2 * fb, s.maxStep);
        int gw = gridSide(s);
        int px0 = bx0 + ox;
        int py0 = by0 + oy;
        BucketGeometry geometry = new BucketGeometry(px0, py0, SIDE, SIDE, gw, gw, fb + m, s, m, m, m + window,
            m + window);
        return new Patch(bx, by, geometry, px0 * sps - fb - m, py0 * sps - fb - m, ox * sps - m, oy * sps - m);
    }

    /**
     * A patch's pixel offset in its bucket along one axis, inside the cell [cellStart, cellStart +
     * cell) and with its grid inside the bucket's, aligned to the coarsest nodes; -1 when none fits.
     */
    private static int offset(SamplerSettings s, int bucketPixels, int cellStart, int cell, int hash) {
        int sps = s.subpixelsPerPixel;
        int fb = s.filterBorder;
        int m = 2 * s.maxStep;
        int bucketGrid = roundUp(bucketPixels * sps + 2 * fb, s.maxStep) + 1;
        int patchGrid = gridSide(s);
        int align = Math.max(1, s.maxStep / sps);
        List<Integer> valid = new ArrayList<>();
        for (int o = cellStart; o + SIDE <= Math.min(cellStart + cell, bucketPixels); o++) {
            int gridOffset = o * sps - m;
            if (o % align == 0 && gridOffset >= 0 && gridOffset % s.maxStep == 0 && gridOffset + patchGrid <= bucketGrid) {
                valid.add(o);
            }
        }
        return valid.isEmpty() ? -1 : valid.get(Math.floorMod(hash, valid.size()));
    }

    /** A patch grid's side in points: the window (the patch and its filter footprint) and two coarse steps around it. */
    private static int gridSide(SamplerSettings s) {
        return roundUp(SIDE * s.subpixelsPerPixel + 2 * s.filterBorder, s.maxStep) + 1 + 4 * s.maxStep;
    }

    private static int roundUp(int v, int step) {
        return (v + step - 1) / step * step;
    }

    /** A SplitMix64 finaliser of the cell's index. */
    private static long mix(long z) {
        z = (z + 0x9E3779B97F4A7C15L) * 0xBF58476D1CE4E5B9L;
        z = (z ^ (z >>> 27)) * 0x94D049BB133111EBL;
        return z ^ (z >>> 31);
    }
}
