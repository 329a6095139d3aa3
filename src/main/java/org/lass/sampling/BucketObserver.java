package org.lass.sampling;

import org.lass.grid.SampleGrid;

/**
 * Sees each bucket's samples after refinement and before filtering (the training writer reads
 * the full-depth grid here). Called from render threads; {@code sequence} is the bucket's position
 * in the bucket order, so observers can put their output in an order that does not depend on the
 * thread count.
 */
@FunctionalInterface
public interface BucketObserver {
    void bucketDone(int sequence, BucketGeometry bucket, SampleGrid grid) throws Exception;
}
