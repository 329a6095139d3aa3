package org.lass.bench;

import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.lass.model.ModelTarget;

/** A training set of the bench: feature set, label rule and target (class or score). */
public record Variant(FeatureSet featureSet, LabelKind label, double threshold, double levelScale,
                      ModelTarget target) {
    public LabelRule rule() {
        return new LabelRule(label, threshold, levelScale);
    }

    public String id() {
        return featureSet.id() + "-" + label.id() + (target == ModelTarget.SCORE ? "-score"
            : "-t" + BenchText.trim(threshold) + "-f" + BenchText.trim(levelScale));
    }
}
