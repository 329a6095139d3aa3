package org.lass.model;

/**
 * What the compiled back ends ({@link CompiledJ48Backend}, {@link CompiledTreesBackend}) share: the
 * generated source, the feature count and node count, and reentrance. Their code is a function of
 * its argument (and of final arrays), so one instance serves every thread.
 */
abstract class CompiledBackend implements RefineClassifier {
    private final String source;
    private final int featureCount;
    private final int treeNodes;

    CompiledBackend(String source, int featureCount, int treeNodes) {
        this.source = source;
        this.featureCount = featureCount;
        this.treeNodes = treeNodes;
    }

    /** {@code this}: the compiled code keeps no per-query state. */
    @Override
    public final RefineClassifier copyForThread() {
        return this;
    }

    @Override
    public final int featureCount() {
        return featureCount;
    }

    /** Number of tree nodes compiled (internal nodes and leaves, over all trees). */
    public final int treeNodes() {
        return treeNodes;
    }

    /** The generated Java source, for inspection. */
    public final String source() {
        return source;
    }
}
