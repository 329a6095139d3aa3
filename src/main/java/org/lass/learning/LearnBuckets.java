package org.lass.learning;

import org.lass.sampling.SamplerSettings;
/**
 * A share F of a grid's cells on a rank-1 lattice, so they spread over the whole grid (every row
 * and column, no band): the cells that hold a {@code --learn} render's patches ({@link
 * LearnPatches}). Cell (x, y) is chosen when {@code k = x + s*y + N/2} starts a new integer of
 * {@code k*F}, with {@code N = round(1/F)}; for F = 1/N that is exactly {@code k mod N == 0}, one
 * cell in N. The stride s is the one whose lattice has the longest shortest vector (the most even
 * spread), so neighbouring chosen cells are about sqrt(N) apart. Also the buckets of an image.
 */
public final class LearnBuckets {
    private LearnBuckets() {
    }

    /** The one check of a learning share (of buckets or of pixels): in (0, 1). */
    static void requireShare(double share) {
        if (!(share > 0 && share < 1)) {
            throw new IllegalArgumentException("the learning share must be in (0, 1), got " + share);
        }
    }

    /**
     * The chosen buckets of a {@code bucketsX} x {@code bucketsY} grid, row-major.
     *
     * @throws IllegalArgumentException when the share is not in (0, 1)
     */
    public static boolean[] select(int bucketsX, int bucketsY, double share) {
        requireShare(share);
        int period = (int) Math.max(1, Math.round(1 / share));
        int stride = stride(period);
        boolean[] chosen = new boolean[bucketsX * bucketsY];
        for (int by = 0; by < bucketsY; by++) {
            for (int bx = 0; bx < bucketsX; bx++) {
                long k = bx + (long) stride * by + period / 2;
                chosen[bx + by * bucketsX] = Math.floor(k * share + 1e-9) != Math.floor((k - 1) * share + 1e-9);
            }
        }
        return chosen;
    }

    /** The buckets of an image: {@code ceil(size / bucketSize)} per axis, with the sampler's clamped bucket size. */
    public static int bucketsAlong(int pixels, int requestedBucketSize) {
        int size = SamplerSettings.clampBucketSize(requestedBucketSize);
        return (pixels + size - 1) / size;
    }

    /** The stride in 1..N-1 whose lattice {x + s*y = 0 mod N} has the longest shortest non-zero vector. */
    static int stride(int period) {
        if (period <= 2) {
            return 1;
        }
        int best = 1;
        long bestLength = -1;
        for (int s = 1; s < period; s++) {
            // Row dy's shortest vector has dx the residue of -s*dy nearest 0; row 0's is (N, 0). Rows
            // with dy^2 at or past the shortest so far cannot beat it: O(N^1.5) in all, not O(N^3).
            long shortest = (long) period * period;
            for (long dy = 1; dy * dy < shortest; dy++) {
                long m = Math.floorMod(-s * dy, (long) period);
                long dx = Math.min(m, period - m);
                shortest = Math.min(shortest, dx * dx + dy * dy);
            }
            if (shortest > bestLength) {
                bestLength = shortest;
                best = s;
            }
        }
        return best;
    }
}
