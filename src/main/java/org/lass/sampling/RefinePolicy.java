package org.lass.sampling;

import org.lass.grid.Node;
import org.lass.grid.SampleGrid;

/**
 * Decides, node by node, whether the refiner subdivides. One decision per visited node whose side
 * is larger than the finest step; the node's four corners are always sampled when it is asked.
 *
 * <p>Instances are used by one render thread each (see {@link PolicyFactory}), so they may keep
 * scratch buffers. A decision must not allocate on the hot path.
 */
public interface RefinePolicy {
    /** Short lowercase name, as on the command line. */
    String name();

    /**
     * Whether this policy needs the full-depth samples of each bucket before deciding (the oracle).
     * When true, the refiner traces the whole bucket grid first, hands it to
     * {@link #beginBucket(SampleGrid)}, and copies samples from it instead of tracing them again;
     * only the samples that the decisions take count as the policy's cost.
     */
    default boolean needsFullDepth() {
        return false;
    }

    /**
     * Whether decisions read samples beyond the node's corners. When true, the refiner traces the
     * bucket's coarse grid (every corner of a top-level node) before the first decision, and a
     * refined node's five new points before deciding any of its children. Those samples are taken
     * anyway, so the cost is unchanged; only the order of tracing differs from Sunflow's, which
     * changes no sample value unless the scene uses an order-dependent cache (irradiance cache).
     */
    default boolean wantsContext() {
        return false;
    }

    /** Called before the first decision in a bucket; {@code fullDepth} is null unless needed. */
    default void beginBucket(SampleGrid fullDepth) {
    }

    /** True to refine the node into four children. */
    boolean refine(Node node);
}
