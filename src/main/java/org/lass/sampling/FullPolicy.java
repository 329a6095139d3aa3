package org.lass.sampling;

import org.lass.grid.Node;

/** Refines every node: uniform supersampling at the full depth; the reference and the training pass. */
public final class FullPolicy implements RefinePolicy {
    @Override
    public String name() {
        return "full";
    }

    @Override
    public boolean refine(Node node) {
        return true;
    }
}
