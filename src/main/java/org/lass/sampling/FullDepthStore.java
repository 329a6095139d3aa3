package org.lass.sampling;

import java.util.concurrent.ConcurrentHashMap;
import org.lass.grid.SampleGrid;

/**
 * The full-depth grids of every bucket of one render, recorded once (as an observer of a
 * {@code full} render) and then replayed: a replayed render copies samples instead of tracing, so
 * any policy's decisions, sample counts and image can be reproduced exactly without tracing a ray.
 * Valid only for renders of the same scene with the same grid settings.
 */
public final class FullDepthStore implements BucketObserver {
    private final ConcurrentHashMap<Long, SampleGrid> grids = new ConcurrentHashMap<>();

    @Override
    public void bucketDone(int sequence, BucketGeometry bucket, SampleGrid grid) {
        if (grid.firstUnsampled() >= 0) {
            throw new IllegalStateException("a full-depth store must record a full render");
        }
        grids.put(key(bucket.x0(), bucket.y0()), grid);
    }

    /** The recorded grid of the bucket whose first pixel is (x0, y0), or null. */
    public SampleGrid get(int x0, int y0) {
        return grids.get(key(x0, y0));
    }

    public int buckets() {
        return grids.size();
    }

    private static long key(int x0, int y0) {
        return ((long) x0 << 32) | (y0 & 0xffffffffL);
    }
}
