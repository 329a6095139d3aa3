package org.lass.sampling;

import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import org.lass.grid.SampleGrid;

/**
 * The samples a render that learns traced in its patches ({@code learning.LearnPatches}), kept for the
 * buckets the patches lie in: those buckets take them instead of tracing them again, and end with
 * every patch sample in their grid, so a patch's pixels are at full depth in the image and no ray
 * of the learning phase is traced twice.
 */
public final class PatchSamples {
    /** A patch's grid and where its point (0, 0) sits in the bucket's grid. */
    record Known(SampleGrid grid, int offsetX, int offsetY) {
    }

    private final Map<Long, List<Known>> byBucket = new ConcurrentHashMap<>();

    /** Keeps a traced patch for its bucket. */
    public void add(Patch patch, SampleGrid grid) {
        byBucket.computeIfAbsent(key(patch.bucketX(), patch.bucketY()), k -> new CopyOnWriteArrayList<>())
            .add(new Known(grid, patch.offsetX(), patch.offsetY()));
    }

    /** The patches of bucket (bx, by), or null when it has none. */
    List<Known> of(int bx, int by) {
        return byBucket.get(key(bx, by));
    }

    /** Drops the patches of bucket (bx, by) once it is rendered. */
    void release(int bx, int by) {
        byBucket.remove(key(bx, by));
    }

    /** One number for bucket (bx, by). */
    static long key(int bx, int by) {
        return ((long) bx << 32) | (by & 0xffffffffL);
    }
}
