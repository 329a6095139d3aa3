package org.lass.model;

/**
 * A trained refine decision, queried once per node by the learned policy. No Weka types appear
 * here so the sampler does not depend on Weka.
 *
 * <p>Thread safety: an instance may hold per-query scratch state. Call {@link #copyForThread()}
 * once per render thread and use each copy from one thread only. Implementations that are
 * stateless return {@code this}.
 */
public interface RefineClassifier {
    /**
     * The model's probability that the node needs refinement, in [0, 1].
     *
     * @param features the node's features in {@link org.lass.features.FeatureSchema} order, all
     *     finite; the array is read, never kept or changed
     */
    double probabilityOfRefine(double[] features);

    /** An instance for the calling thread's exclusive use (may be {@code this} when reentrant). */
    RefineClassifier copyForThread();

    /**
     * True when the model is a regression of the node's label score: {@link #probabilityOfRefine}
     * then returns the predicted score (at least 0, not bounded by 1) and the policy compares it
     * with a score threshold instead of a probability cutoff.
     */
    default boolean predictsScore() {
        return false;
    }

    /** Number of features expected in {@link #probabilityOfRefine}. */
    int featureCount();

    /** A short description for logs, e.g. {@code compiled J48 (41 nodes)}. */
    String describe();
}
