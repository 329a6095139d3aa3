package org.lass.learning;

import java.util.ArrayList;
import java.util.List;
import java.util.TreeMap;
import java.util.function.DoubleFunction;
import org.lass.grid.SampleGrid;
import org.lass.sampling.BucketGeometry;
import org.lass.sampling.BucketObserver;
import org.lass.sampling.GridReplay;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.SamplerSettings;

/**
 * Sets a learned policy's quality from the buckets a render traced at full depth: it keeps (a
 * spread subset of) their grids, replays any policy on them without tracing a ray, and measures
 * the squared error against full depth and the samples taken. {@link #match} picks the model's
 * cutoff that takes fewest samples while its error stays within a reference policy's (Sunflow's
 * contrast rule at the render's own threshold), with a stated confidence that this holds on the
 * whole image and not only on the kept buckets: a learned render at the quality the user's
 * settings would have given, not at a threshold tuned per scene. A learned model is replayed
 * from its outputs computed once ({@link ModelReplay}).
 */
public final class QualityMatch implements BucketObserver {
    private final int expected;
    private final int maxBuckets;
    private final int threads;
    private final TreeMap<Integer, Recorded> recorded = new TreeMap<>();

    /** A kept bucket: its full-depth grid and, once computed, its full-depth pixels. */
    private static final class Recorded {
        private final SampleGrid grid;
        private final BucketGeometry geometry;
        private final float[][] pixels = new float[1][];

        Recorded(SampleGrid grid, BucketGeometry geometry) {
            this.grid = grid;
            this.geometry = geometry;
        }

        SampleGrid grid() {
            return grid;
        }

        BucketGeometry geometry() {
            return geometry;
        }

        /** A holder the refiner fills with the full-depth pixels on first use and reads after. */
        float[][] fullPixels() {
            return pixels;
        }
    }

    /** What a policy costs and how far it is from full depth on the kept buckets (each one's error in sequence order). */
    public record Cost(double squaredError, long samples, double[] bucketErrors) {
    }

    /** The chosen cutoff with its cost and the reference's. */
    public record Match(double cutoff, Cost cost, Cost reference, boolean reached, int evaluated) {
        /**
         * Whether the reference policy should render instead: the model matched its error at no
         * cutoff, or only with at least as many samples (the reference is then the cheaper one).
         */
        public boolean referenceIsCheaper() {
            return !reached || cost.samples() >= reference.samples();
        }
    }

    /**
     * @param expected how many buckets the observer will see (sequences 0 .. expected - 1)
     * @param maxBuckets most kept, spread evenly over the sequence
     * @param threads threads the replays may use
     */
    public QualityMatch(int expected, int maxBuckets, int threads) {
        if (expected < 1 || maxBuckets < 1) {
            throw new IllegalArgumentException("a quality match needs at least one bucket");
        }
        this.expected = expected;
        this.maxBuckets = maxBuckets;
        this.threads = Math.max(1, threads);
    }

    @Override
    public void bucketDone(int sequence, BucketGeometry bucket, SampleGrid grid) {
        if (!kept(sequence)) {
            return;
        }
        synchronized (recorded) {
            recorded.put(sequence, new Recorded(grid, bucket));
        }
    }

    /** Whether the bucket of this sequence number is kept: every one, or an even spread of {@code maxBuckets}. */
    boolean kept(int sequence) {
        if (expected <= maxBuckets) {
            return true;
        }
        return (long) sequence * maxBuckets / expected != ((long) sequence - 1) * maxBuckets / expected || sequence == 0;
    }

    /** Buckets kept so far. */
    public int buckets() {
        synchronized (recorded) {
            return recorded.size();
        }
    }

    /**
     * The summed squared error and samples of a policy over the kept buckets, replayed on up to
     * {@code threads} threads; the sum runs in sequence order, so the result does not depend on them.
     */
    public Cost cost(PolicyFactory policies, SamplerSettings settings) {
        List<Recorded> buckets = recordedBuckets();
        double[] errors = new double[buckets.size()];
        long[] samples = new long[buckets.size()];
        ThreadLocal<GridReplay> replays = ThreadLocal.withInitial(() ->
            new GridReplay(settings, policies.create(settings)));
        ReplayThreads.run(threads, buckets.size(), b -> {
            GridReplay.Replayed r = replays.get().replay(buckets.get(b).grid(), buckets.get(b).geometry(),
                buckets.get(b).fullPixels());
            errors[b] = r.squaredError();
            samples[b] = r.samples();
        });
        double error = 0;
        long taken = 0;
        for (int b = 0; b < errors.length; b++) {
            error += errors[b];
            taken += samples[b];
        }
        return new Cost(error, taken, errors);
    }

    private List<Recorded> recordedBuckets() {
        synchronized (recorded) {
            return new ArrayList<>(recorded.values());
        }
    }

    /** Halvings of the continuous cutoff search: the cutoff is found to 1/1024 of its range. */
    static final int SEARCH_STEPS = 10;

    /**
     * The cutoff of {@code model} that takes fewest samples with an error at most {@code slack}
     * times the reference's, by bisection over a continuous cutoff (the error is taken to grow
     * with it). The model's output for every node of the kept grids is computed once, so each
     * cutoff tried costs a replay without features or model queries. When even the most refining
     * cutoff exceeds the target, it is returned, marked not reached.
     *
     * @param slack the error allowed on the kept buckets over the reference's: above 1 when the
     *     rest of the image needs less (the buckets rendered at full depth have no error)
     */
    public Match match(PolicyFactory reference, LearnedModel model, double slack, double confidence,
                       SamplerSettings settings) {
        return matches(reference, model, slack, new double[] {confidence}, settings)[0];
    }

    /** {@link #match} at each of {@code confidences}, the model's outputs and the reference replayed once. */
    public Match[] matches(PolicyFactory reference, LearnedModel model, double slack, double[] confidences,
                           SamplerSettings settings) {
        if (!(slack >= 1) || Double.isInfinite(slack)) {
            throw new IllegalArgumentException("the error slack must be a finite number >= 1, got " + slack);
        }
        for (double confidence : confidences) {
            if (!(confidence >= 0.5 && confidence < 1)) {
                throw new IllegalArgumentException("the match confidence must be in [0.5, 1), got " + confidence);
            }
        }
        ModelReplay replay = replay(model, settings);
        Cost reached = cost(reference, settings);
        Match[] found = new Match[confidences.length];
        for (int k = 0; k < confidences.length; k++) {
            double confidence = confidences[k];
            java.util.function.Predicate<Cost> within = c -> confidence == 0.5
                ? c.squaredError() <= reached.squaredError() * slack
                : ratioQuantile(c.bucketErrors(), reached.bucketErrors(), confidence) <= slack;
            Search at = search(replay.family(), within, settings);
            found[k] = new Match(model.cutoffAt(at.at()), at.cost(), reached, at.reached(), at.evaluated());
        }
        return found;
    }

    /**
     * Where a one-parameter family of policies meets {@code within}: u in [0, 1], with policies
     * that refine less (fewer samples, more error) as u grows.
     *
     * @param at the largest u whose policy is within, or 0 (marked not reached) when none is
     * @param cost that policy's cost on the kept buckets
     * @param evaluated policies replayed
     */
    public record Search(double at, Cost cost, boolean reached, int evaluated) {
    }

    /**
     * The largest u of {@code family} whose cost is {@code within}, by bisection to 1/2^{@link
     * #SEARCH_STEPS} (the error is taken to grow with u).
     */
    public Search search(DoubleFunction<PolicyFactory> family, java.util.function.Predicate<Cost> within,
                  SamplerSettings settings) {
        int evaluated = 1;
        Cost most = cost(family.apply(0), settings);
        if (!within.test(most)) {
            return new Search(0, most, false, evaluated);
        }
        Cost least = cost(family.apply(1), settings);
        evaluated++;
        if (within.test(least)) {
            return new Search(1, least, true, evaluated);
        }
        double lo = 0;
        Cost loCost = most;
        double hi = 1;
        for (int k = 0; k < SEARCH_STEPS; k++) {
            double mid = (lo + hi) / 2;
            Cost c = cost(family.apply(mid), settings);
            evaluated++;
            if (within.test(c)) {
                lo = mid;
                loCost = c;
            } else {
                hi = mid;
            }
        }
        return new Search(lo, loCost, true, evaluated);
    }

    /** The pixels of each kept bucket, in sequence order (as {@link Cost#bucketErrors}). */
    public double[] bucketPixels() {
        List<Recorded> buckets = recordedBuckets();
        double[] pixels = new double[buckets.size()];
        for (int b = 0; b < pixels.length; b++) {
            pixels[b] = (double) buckets.get(b).geometry().width() * buckets.get(b).geometry().height();
        }
        return pixels;
    }

    /** Bootstrap resamples of the kept buckets in {@link #ratioQuantile}. */
    static final int RESAMPLES = 400;

    /**
     * The {@code q} quantile of the ratio of summed errors, {@code mine} over {@code reference},
     * over bootstrap resamples of the kept buckets (the same buckets for both, seeded): how far
     * the ratio on the whole image may be above the one measured on a few buckets. A reference
     * without error gives infinity unless {@code mine} has none either.
     */
    static double ratioQuantile(double[] mine, double[] reference, double q) {
        int n = mine.length;
        if (n == 0 || reference.length != n) {
            throw new IllegalArgumentException("bucket errors of " + n + " and " + reference.length + " buckets");
        }
        java.util.SplittableRandom random = new java.util.SplittableRandom(0x5EED);
        double[] ratios = new double[RESAMPLES];
        for (int r = 0; r < RESAMPLES; r++) {
            double a = 0;
            double b = 0;
            for (int k = 0; k < n; k++) {
                int pick = random.nextInt(n);
                a += mine[pick];
                b += reference[pick];
            }
            ratios[r] = b > 0 ? a / b : a > 0 ? Double.POSITIVE_INFINITY : 0;
        }
        java.util.Arrays.sort(ratios);
        return ratios[Math.min(RESAMPLES - 1, (int) Math.floor(q * RESAMPLES))];
    }

    /** What {@code model} at {@code cutoff} costs on the kept buckets, replayed from its precomputed outputs. */
    Cost replayedCost(LearnedModel model, double cutoff, SamplerSettings settings) {
        return cost(replay(model, settings).at(cutoff), settings);
    }

    /**
     * The model's output for every decision node of every kept grid, computed once on up to
     * {@code threads} threads, so that the replays of its cutoffs need no query.
     */
    public ModelReplay replay(LearnedModel model, SamplerSettings s) {
        List<Recorded> buckets = recordedBuckets();
        List<SampleGrid> grids = new ArrayList<>(buckets.size());
        List<BucketGeometry> geometries = new ArrayList<>(buckets.size());
        for (Recorded r : buckets) {
            grids.add(r.grid());
            geometries.add(r.geometry());
        }
        return ModelReplay.of(model, grids, geometries, threads, s);
    }

    /**
     * A match over the same kept buckets (the grids shared, not copied) whose {@link #clear} drops
     * only its own list: a render to a quality hands it to its waves, which drop theirs after the
     * last, while an animation's later frames keep these for their own waves ({@link FrameCarry}).
     */
    QualityMatch sharing() {
        QualityMatch copy = new QualityMatch(expected, maxBuckets, threads);
        synchronized (recorded) {
            copy.recorded.putAll(recorded);
        }
        return copy;
    }

    /** Drops the kept grids. */
    public void clear() {
        synchronized (recorded) {
            recorded.clear();
        }
    }
}
