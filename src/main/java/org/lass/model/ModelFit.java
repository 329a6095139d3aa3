package org.lass.model;

import java.util.ArrayList;
import java.util.List;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;

/**
 * Whether a model fits a render: the depths, feature set, label kind and threshold it was trained
 * with against those of the render. Metadata unknown in the model (imported models) is not compared.
 */
final class ModelFit {
    private ModelFit() {
    }

    /** Every way a model with these label settings does not fit the render; empty when it fits. */
    static List<String> problems(ModelLabelSettings labels, int minDepth, int maxDepth, FeatureSet featureSet, LabelKind labelKind,
                                 Double threshold) {
        List<String> problems = new ArrayList<>();
        if (labels.aaMaxDepth() != null && labels.aaMaxDepth() != maxDepth) {
            problems.add("model was trained at aa depth " + labels.aaMaxDepth() + ", render uses depth " + maxDepth);
        }
        if (labels.aaMinDepth() != null && labels.aaMinDepth() != minDepth) {
            problems.add("model was trained at aa min depth " + labels.aaMinDepth() + ", render uses min depth " + minDepth);
        }
        if (featureSet != null && labels.featureSet() != featureSet) {
            problems.add("model uses the " + labels.featureSet().id() + " feature set, render uses " + featureSet.id());
        }
        if (labelKind != null && labels.labelKind() != null && labels.labelKind() != labelKind) {
            problems.add("model was trained on " + labels.labelKind().id() + " labels, render asks for " + labelKind.id());
        }
        if (threshold != null && labels.threshold() != null && Double.compare(labels.threshold(), threshold) != 0) {
            problems.add("model was trained at threshold " + labels.threshold() + ", render asks for " + threshold);
        }
        return problems;
    }
}
