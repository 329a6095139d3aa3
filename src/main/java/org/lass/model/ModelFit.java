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

    /** Every way a model with {@code info} does not fit the render; empty when it fits. */
    static List<String> problems(ModelInfo info, int minDepth, int maxDepth, FeatureSet featureSet, LabelKind labelKind,
                                 Double threshold) {
        List<String> problems = new ArrayList<>();
        if (info.aaMaxDepth() != null && info.aaMaxDepth() != maxDepth) {
            problems.add("model was trained at aa depth " + info.aaMaxDepth() + ", render uses depth " + maxDepth);
        }
        if (info.aaMinDepth() != null && info.aaMinDepth() != minDepth) {
            problems.add("model was trained at aa min depth " + info.aaMinDepth() + ", render uses min depth " + minDepth);
        }
        if (featureSet != null && info.featureSet() != featureSet) {
            problems.add("model uses the " + info.featureSet().id() + " feature set, render uses " + featureSet.id());
        }
        if (labelKind != null && info.labelKind() != null && info.labelKind() != labelKind) {
            problems.add("model was trained on " + info.labelKind().id() + " labels, render asks for " + labelKind.id());
        }
        if (threshold != null && info.threshold() != null && Double.compare(info.threshold(), threshold) != 0) {
            problems.add("model was trained at threshold " + info.threshold() + ", render asks for " + threshold);
        }
        return problems;
    }

}
