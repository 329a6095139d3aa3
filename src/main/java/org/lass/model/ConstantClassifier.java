package org.lass.model;

import weka.classifiers.AbstractClassifier;
import weka.core.Capabilities;
import weka.core.Instance;
import weka.core.Instances;

/**
 * A Weka classifier that gives every node the same probability of "refine". The trainer saves one
 * (probability 0: never refine) when the training data hold a single class, e.g. a flat scene.
 */
public final class ConstantClassifier extends AbstractClassifier {
    private static final long serialVersionUID = 1L;

    private final double probabilityOfRefine;

    public ConstantClassifier(double probabilityOfRefine) {
        if (!(probabilityOfRefine >= 0 && probabilityOfRefine <= 1)) {
            throw new IllegalArgumentException("probability must be in [0, 1]: " + probabilityOfRefine);
        }
        this.probabilityOfRefine = probabilityOfRefine;
    }

    public double probabilityOfRefine() {
        return probabilityOfRefine;
    }

    @Override
    public Capabilities getCapabilities() {
        Capabilities c = super.getCapabilities();
        c.disableAll();
        c.enable(Capabilities.Capability.NUMERIC_ATTRIBUTES);
        c.enable(Capabilities.Capability.NOMINAL_CLASS);
        c.enable(Capabilities.Capability.MISSING_CLASS_VALUES);
        c.setMinimumNumberInstances(0);
        return c;
    }

    /** Nothing to learn: the probability is fixed at construction. */
    @Override
    public void buildClassifier(Instances data) {
    }

    @Override
    public double[] distributionForInstance(Instance instance) {
        return new double[] {1 - probabilityOfRefine, probabilityOfRefine};
    }

    @Override
    public String toString() {
        return "ConstantClassifier: P(refine) = " + probabilityOfRefine;
    }
}
