package org.lass.model;

import weka.classifiers.Classifier;
import weka.classifiers.meta.CostSensitiveClassifier;
import weka.classifiers.trees.J48;
import weka.core.Instances;

/** The choice of query back end for a model's classifier: compiled where possible, Weka otherwise. */
final class QueryBackends {
    private QueryBackends() {
    }

    /**
     * A query back end: with {@code preferCompiled}, a J48, REPTree, RandomForest or
     * AdditiveRegression over REPTrees (plain, or inside a {@link CostSensitiveClassifier} that
     * reweights rather than minimising expected cost) compiled with Janino, and a
     * {@link ConstantClassifier} as a constant; otherwise, for every other classifier, and for a
     * tree ensemble whose structure the compiler does not handle, the {@link WekaBackend}. For a
     * score model ({@link ModelTarget#SCORE}) the back end {@linkplain RefineClassifier#predictsScore()
     * predicts the score}.
     */
    static RefineClassifier of(Classifier classifier, Instances header, boolean preferCompiled) {
        if (preferCompiled) {
            Classifier c = classifier;
            if (c instanceof CostSensitiveClassifier cost && !cost.getMinimizeExpectedCost()) {
                c = cost.getClassifier();
            }
            if (c instanceof J48 j48) {
                return CompiledJ48Backend.compile(j48, header);
            }
            if (CompiledTreesBackend.handles(c)) {
                try {
                    return CompiledTreesBackend.compile(c, header);
                } catch (IllegalArgumentException unsupported) {
                    // A structure the compiler does not reproduce (e.g. nominal splits): Weka answers instead.
                    return new WekaBackend(classifier, header);
                }
            }
            if (c instanceof ConstantClassifier constant) {
                return new ConstantBackend(constant.probabilityOfRefine(), header.numAttributes() - 1);
            }
        }
        return new WekaBackend(classifier, header);
    }

    /** A never-changing probability (single-class training data). */
    record ConstantBackend(double probability, int featureCount) implements RefineClassifier {
        @Override
        public double probabilityOfRefine(double[] features) {
            return probability;
        }

        @Override
        public RefineClassifier copyForThread() {
            return this;
        }

        @Override
        public String describe() {
            return "constant P(refine) = " + probability;
        }
    }
}
