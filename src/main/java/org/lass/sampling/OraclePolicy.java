package org.lass.sampling;

import org.lass.features.LabelRule;
import org.lass.grid.Node;
import org.lass.grid.SampleGrid;

/**
 * Refines exactly where the node's label is "refine": the bound no classifier using these labels
 * can beat. Labels are computed on the bucket's full-depth samples, thresholds per level by the
 * {@link LabelRule}.
 */
public final class OraclePolicy implements RefinePolicy {
    private final LabelRule rule;
    private final Node fullNode = new Node();
    private SampleGrid fullDepth;

    public OraclePolicy(LabelRule rule) {
        this.rule = rule;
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
        return rule.refine(fullNode);
    }
}
