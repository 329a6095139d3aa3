package org.lass.render;

import java.nio.charset.StandardCharsets;
import java.util.LinkedHashMap;
import java.util.Map;

import org.lass.features.FeatureSet;
import org.lass.features.LabelRule;
import org.lass.io.Sha256;
import org.lass.model.ModelTarget;
import org.lass.sampling.SamplerSettings;
import org.lass.training.TrainerOptions;

/**
 * What a model learned in a render depends on, the key of its {@link ModelStore} entry: the scene's
 * set ({@code scene.SceneSet}: its files, the camera and the frame aside) and the settings of its
 * learning as the render applies them: the grid's aa depths, filter and rays per point ({@code
 * aa.samples}), the label (kind, threshold, level scale), the feature set, the classifier with its
 * class balance and instance limit, and the target. Not in it: the resolution, the camera, the
 * frame, threads, buckets, the contrast threshold, jitter, the cutoff and the patch share (a
 * stored model's cutoff is matched again in each render that uses it).
 */
record StoreKey(String sceneSet, int aaMin, int aaMax, String filter, int samples, String label, double threshold,
                double levelScale, String features, String classifier, String balance, int maxInstances,
                String target) {
    /** Version of the key's layout: a change of what is keyed must not reuse older entries. */
    static final int LAYOUT = 1;

    /** The key of a learning render over {@code sceneSet}, with the grid it lays out and its learning's settings. */
    static StoreKey of(String sceneSet, SamplerSettings grid, LabelRule rule, FeatureSet features,
                       TrainerOptions trainer, ModelTarget target) {
        return new StoreKey(sceneSet, grid.minDepth, grid.maxDepth, grid.filterName, grid.samplesPerPoint,
            rule.kind().id(), rule.threshold(), rule.levelScale(), features.id(),
            trainer.classifier.trim().replaceAll("\\s+", " "), trainer.balance.id(), trainer.maxInstances,
            target.id());
    }

    /** The parts in plain text, in a fixed order (the sidecar's {@code key parts}). */
    Map<String, Object> parts() {
        Map<String, Object> parts = new LinkedHashMap<>();
        parts.put("layout", LAYOUT);
        parts.put("sceneSet", sceneSet);
        parts.put("aa", aaMin + " " + aaMax);
        parts.put("filter", filter);
        parts.put("samples", samples);
        parts.put("label", label);
        parts.put("threshold", threshold);
        parts.put("levelScale", levelScale);
        parts.put("features", features);
        parts.put("classifier", classifier);
        parts.put("balance", balance);
        parts.put("maxInstances", maxInstances);
        parts.put("target", target);
        return parts;
    }

    /** The parts as "name=value" lines: what {@link #hex} hashes. */
    String text() {
        StringBuilder text = new StringBuilder();
        for (Map.Entry<String, Object> part : parts().entrySet()) {
            text.append(part.getKey()).append('=').append(part.getValue()).append('\n');
        }
        return text.toString();
    }

    /** Lower-case hex SHA-256 of {@link #text}: the entry's file name. */
    String hex() {
        return Sha256.hex(text().getBytes(StandardCharsets.UTF_8));
    }
}
