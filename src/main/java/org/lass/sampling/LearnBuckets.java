package org.lass.sampling;

/**
 * Which buckets a {@code --learn} render traces at full depth first: a share F of them on a
 * rank-1 lattice in bucket-grid coordinates, so they spread over the whole image (every row and
 * column of buckets, no band). Bucket (bx, by) is chosen when {@code k = bx + s*by + N/2} starts a
 * new integer of {@code k*F}, with {@code N = round(1/F)}; for F = 1/N that is exactly
 * {@code k mod N == 0}, one bucket in N. The stride s is the one whose lattice has the longest
 * shortest vector (the most even spread), so neighbouring chosen buckets are about sqrt(N) apart.
 */
public final class LearnBuckets {
    /** Default share: one bucket in ten (0.05 and 0.03 measured worse: too few buckets to match on; docs/design.md). */
    public static final double DEFAULT_SHARE = 0.1;
    /**
     * Most buckets the default share takes: 24 to train (a model keeps 20,000 nodes, about four
     * buckets' worth) and 24 to match the cutoff on (what the quality match keeps); more would
     * only cost full-depth time on a large image.
     */
    public static final int DEFAULT_MAX_BUCKETS = 48;
    /**
     * Fewest buckets the default share takes, while that stays within {@link #DEFAULT_MAX_SHARE}: 8
     * to train and 8 held out for the quality match (with 5 held out, gumbo_teapot at 400x225
     * landed 1.5 dB under the rule; with 8, 0.3 dB).
     */
    public static final int DEFAULT_MIN_BUCKETS = 16;
    /** Largest share the default takes on a small image. */
    public static final double DEFAULT_MAX_SHARE = 0.25;

    private LearnBuckets() {
    }

    /**
     * The chosen buckets of a {@code bucketsX} x {@code bucketsY} grid, row-major.
     *
     * @throws IllegalArgumentException when the share is not in (0, 1)
     */
    public static boolean[] select(int bucketsX, int bucketsY, double share) {
        if (!(share > 0 && share < 1)) {
            throw new IllegalArgumentException("the learning share must be in (0, 1), got " + share);
        }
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

    /**
     * The default share for a grid of buckets: {@link #DEFAULT_SHARE}, less on a large image so that
     * about {@link #DEFAULT_MAX_BUCKETS} buckets are chosen, more on a small one so that about
     * {@link #DEFAULT_MIN_BUCKETS} are (at most {@link #DEFAULT_MAX_SHARE}).
     */
    public static double defaultShare(int bucketsX, int bucketsY) {
        return defaultShare(bucketsX, bucketsY, DEFAULT_MAX_BUCKETS);
    }

    /** As {@link #defaultShare(int, int)} with another most (a match without training keeps 24 grids). */
    public static double defaultShare(int bucketsX, int bucketsY, int maxBuckets) {
        double n = (double) bucketsX * bucketsY;
        if (n * DEFAULT_SHARE < DEFAULT_MIN_BUCKETS) {
            return Math.min(DEFAULT_MAX_SHARE, DEFAULT_MIN_BUCKETS / n);
        }
        return Math.min(DEFAULT_SHARE, maxBuckets / n);
    }

    /** How many buckets {@link #select} chooses. */
    public static int count(int bucketsX, int bucketsY, double share) {
        int n = 0;
        for (boolean b : select(bucketsX, bucketsY, share)) {
            n += b ? 1 : 0;
        }
        return n;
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
            long shortest = Long.MAX_VALUE;
            for (int dy = 0; dy <= period; dy++) {
                for (int dx = -period; dx <= period; dx++) {
                    if ((dx == 0 && dy == 0) || Math.floorMod(dx + (long) s * dy, period) != 0) {
                        continue;
                    }
                    shortest = Math.min(shortest, (long) dx * dx + (long) dy * dy);
                }
            }
            if (shortest > bestLength) {
                bestLength = shortest;
                best = s;
            }
        }
        return best;
    }
}
