package org.lass.sampling;

import org.lass.grid.SampleGrid;

/**
 * The sampler's public replay API (for {@code org.lass.learning}): a recorded full-depth grid
 * decided again with a policy, tracing nothing, through the sampler's own refiner, so a replay
 * decides, fills and filters exactly as a render would. One instance per thread; {@link
 * BucketPhases} traces the grids (patches at full depth) and renders buckets on the render threads.
 */
public final class GridReplay {
    private final BucketRefiner refiner;

    /** What a policy made of one recorded grid. */
    public record Replayed(double squaredError, long samples) {
    }

    /** A replay of {@code policy} (one thread's) on grids of these settings. */
    public GridReplay(SamplerSettings settings, RefinePolicy policy) {
        this.refiner = new BucketRefiner(settings, null, policy, new int[0], null);
    }

    /**
     * Replays the recorded full-depth grid of {@code bucket} with the policy: the summed squared
     * display-referred error of its filtered pixels against the full-depth ones (all three channels)
     * and the samples the policy took inside the node window.
     *
     * @param fullPixels a holder of the full-depth pixels, filled on first use and read after
     *     (shared between replays of the same grid)
     */
    public Replayed replay(SampleGrid full, BucketGeometry bucket, float[][] fullPixels) {
        double error = refiner.replayError(full, bucket, fullPixels);
        return new Replayed(error, refiner.replaySamples());
    }
}
