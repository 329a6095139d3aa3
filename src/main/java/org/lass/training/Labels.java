package org.lass.training;

import java.nio.file.Path;
import org.lass.features.LabelKind;
import org.lass.model.ModelInfo;
import org.lass.model.ModelTarget;
import weka.core.Instance;

/**
 * How the trainer reads an instance's label: the class, or "score > T" for score ARFFs; and
 * the label kind for error weights.
 */
record Labels(ModelTarget target, double threshold, LabelKind kind, double levelScale) {
    static final Labels CLASS = new Labels(ModelTarget.CLASS, Double.NaN, null, 1.0);

    static Labels of(ModelTarget target, ModelInfo known, Balance balance, Path arff) {
        Double threshold = known == null ? null : known.labels().threshold();
        LabelKind kind = known == null ? null : known.labels().labelKind();
        double scale = known == null ? org.lass.features.LabelRule.PAPER_LEVEL_SCALE : known.labels().levelScale();
        if (target == ModelTarget.CLASS) {
            if (balance == Balance.ERROR) {
                throw new IllegalArgumentException("balance error weighs nodes by their label score, which a class ARFF"
                    + " does not hold: write a score ARFF (--target score)");
            }
            return new Labels(ModelTarget.CLASS, threshold == null ? Double.NaN : threshold, kind, scale);
        }
        if (threshold == null) {
            throw new IllegalArgumentException("score ARFF " + arff + " does not give its label threshold T (no lass-info"
                + " comment, none from the caller): cannot tell refine nodes");
        }
        if (balance == Balance.COST) {
            throw new IllegalArgumentException("balance cost needs a class target (Weka's cost-sensitive classifier);"
                + " for a score ARFF use none, weight or error");
        }
        if (balance == Balance.ERROR && kind == null) {
            throw new IllegalArgumentException("balance error needs the label kind (mean or mse) of score ARFF " + arff);
        }
        return new Labels(target, threshold, kind, scale);
    }

    /** The score's divisor at a node's level: the label threshold there is T times this. */
    double levelFactor(double level) {
        return org.lass.features.LabelRule.levelFactor(levelScale, level);
    }

    boolean score() {
        return target == ModelTarget.SCORE;
    }

    boolean yes(Instance x) {
        return score() ? x.classValue() > threshold * levelFactor(x.value(0)) : x.classValue() == 1;
    }
}
