package org.lass.learning;

import java.io.IOException;
import java.util.concurrent.atomic.AtomicLong;
import org.lass.grid.SampleGrid;
import org.lass.sampling.BucketGeometry;
import org.lass.sampling.BucketObserver;

/**
 * Where a learning render's full-depth patches go: to the node sample that trains, to the quality
 * match, to both, or, held out, even patches to training and odd ones to the match (each numbered
 * from 0 in its own stream); it counts the pixels of the patches it sees (they have no error in
 * the image).
 */
final class PatchRouting implements BucketObserver {
    private final TrainingObserver nodes;
    private final QualityMatch match;
    private final boolean alternate;
    private final AtomicLong pixels = new AtomicLong();

    private PatchRouting(TrainingObserver nodes, QualityMatch match, boolean alternate) {
        this.nodes = nodes;
        this.match = match;
        this.alternate = alternate;
    }

    /** Every patch to the node sample. */
    static PatchRouting toNodes(TrainingObserver nodes) {
        return new PatchRouting(nodes, null, false);
    }

    /** Every patch to the match (a model that is given, not trained). */
    static PatchRouting toMatch(QualityMatch match) {
        return new PatchRouting(null, match, false);
    }

    /** Every patch to both: the match measures on the patches the model trains on. */
    static PatchRouting toBoth(TrainingObserver nodes, QualityMatch match) {
        return new PatchRouting(nodes, match, false);
    }

    /** Even patches to the node sample, odd ones to the match: the match is held out. */
    static PatchRouting alternating(TrainingObserver nodes, QualityMatch match) {
        return new PatchRouting(nodes, match, true);
    }

    @Override
    public void bucketDone(int sequence, BucketGeometry bucket, SampleGrid grid) throws IOException {
        pixels.addAndGet((long) bucket.width() * bucket.height());
        if (alternate) {
            if (sequence % 2 == 0) {
                nodes.bucketDone(sequence / 2, bucket, grid);
            } else {
                match.bucketDone(sequence / 2, bucket, grid);
            }
            return;
        }
        if (nodes != null) {
            nodes.bucketDone(sequence, bucket, grid);
        }
        if (match != null) {
            match.bucketDone(sequence, bucket, grid);
        }
    }

    /** Pixels of the patches seen so far. */
    long pixels() {
        return pixels.get();
    }
}
