package org.lass.sampling;

import org.lass.features.LabelKind;
import org.lass.features.NodeLabel;
import org.lass.grid.Node;
import org.lass.grid.SampleGrid;

/**
 * Refines exactly where the node's label is "refine": the bound no classifier using these labels
 * can beat. Labels are computed on the bucket's full-depth samples.
 */
public final class OraclePolicy implements RefinePolicy {
    private final LabelKind label;
    private final double threshold;
    private final Node fullNode = new Node();
    private SampleGrid fullDepth;

    public OraclePolicy(LabelKind label, double threshold) {
        this.label = label;
        this.threshold = threshold;
    }

    @Override
    public String name() {
        return "oracle";
    }

    @Override
    public boolean needsFullDepth() {
        return true;
    }

    @Override
    public void beginBucket(SampleGrid fullDepth) {
        this.fullDepth = fullDepth;
    }

    @Override
    public boolean refine(Node node) {
        fullNode.set(fullDepth, node.x, node.y, node.step, node.level, node.contrastThreshold);
        return NodeLabel.refine(label, threshold, fullNode);
    }
}
