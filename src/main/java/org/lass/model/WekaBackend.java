package org.lass.model;

import weka.classifiers.AbstractClassifier;
import weka.classifiers.Classifier;
import weka.core.DenseInstance;
import weka.core.Instances;

/**
 * Queries any Weka classifier through {@code distributionForInstance} (class models: P(yes)) or
 * {@code classifyInstance} (score models, a numeric class: the predicted score, negative
 * predictions raised to 0). Each backend owns one
 * {@link DenseInstance} (bound to the header) whose value array is overwritten per query, so a
 * backend is for one thread only; {@link #copyForThread()} gives another thread its own instance
 * and its own copy of the classifier (Weka does not promise that classifiers are reentrant).
 * Weka allocates its result array per query; this back end is the reference, not the fast path.
 */
public final class WekaBackend implements RefineClassifier {
    private final Classifier classifier;
    private final Instances header;
    private final double[] values;
    private final DenseInstance instance;
    private final int featureCount;
    private final int yesIndex;
    private final boolean score;

    /**
     * @param classifier a trained classifier
     * @param header its training header: the features then the class attribute, class index set
     */
    public WekaBackend(Classifier classifier, Instances header) {
        WekaSchema.requireClassLast(header);
        this.classifier = classifier;
        this.header = new Instances(header, 0);
        this.featureCount = header.numAttributes() - 1;
        this.values = new double[header.numAttributes()];
        this.values[featureCount] = weka.core.Utils.missingValue();
        // DenseInstance keeps the array it is given, so writing into `values` updates the instance.
        this.instance = new DenseInstance(1.0, values);
        this.instance.setDataset(this.header);
        this.score = header.classAttribute().isNumeric();
        this.yesIndex = score ? -1 : WekaSchema.yesIndex(header);
    }

    @Override
    public double probabilityOfRefine(double[] features) {
        System.arraycopy(features, 0, values, 0, featureCount);
        try {
            if (score) {
                return Math.max(0.0, classifier.classifyInstance(instance));
            }
            return classifier.distributionForInstance(instance)[yesIndex];
        } catch (Exception e) {
            throw new IllegalStateException("Weka classifier " + classifier.getClass().getName() + " failed: " + e, e);
        }
    }

    @Override
    public RefineClassifier copyForThread() {
        try {
            return new WekaBackend(AbstractClassifier.makeCopy(classifier), header);
        } catch (Exception e) {
            throw new IllegalStateException("cannot copy Weka classifier " + classifier.getClass().getName() + ": " + e, e);
        }
    }

    @Override
    public boolean predictsScore() {
        return score;
    }

    @Override
    public int featureCount() {
        return featureCount;
    }

    public Classifier classifier() {
        return classifier;
    }

    @Override
    public String describe() {
        return "Weka " + classifier.getClass().getSimpleName() + (score ? " (score)" : "");
    }
}
