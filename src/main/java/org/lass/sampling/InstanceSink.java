package org.lass.sampling;

import java.io.IOException;

/** Where training instances go, one per node, in a fixed order (the ARFF writer). */
@FunctionalInterface
public interface InstanceSink {
    void accept(double[] features, boolean refine) throws IOException;
}
