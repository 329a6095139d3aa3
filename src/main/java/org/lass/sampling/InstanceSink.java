package org.lass.sampling;

import java.io.IOException;

/** Where training instances go, one per node, in a fixed order (the ARFF writer). */
@FunctionalInterface
public interface InstanceSink {
    /**
     * One node.
     *
     * @param features the node's features in schema order, all finite
     * @param score the node's label score (what the label thresholds): finite, at least 0
     * @param refine whether the score exceeds the label threshold
     */
    void accept(double[] features, double score, boolean refine) throws IOException;
}
