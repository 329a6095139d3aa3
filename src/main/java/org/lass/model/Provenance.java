package org.lass.model;

import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Where a model came from: how it was made ({@link #ORIGIN_TRAINED} or {@link #ORIGIN_IMPORTED}),
 * the classifier and its options, the training scene or scenes, the instance counts, the
 * cross-validation headline, the Weka version and the time. Tells a reader what the model is;
 * nothing here decides whether a render may use it ({@link ModelLabelSettings} does). Any field may be
 * {@code null}, meaning unknown. Part of {@link ModelInfo}; built with {@link ModelInfo#builder()}.
 *
 * @param origin how the model came to be
 * @param classifierClass the Weka classifier's class name
 * @param classifierOptions its options as one command-line string
 * @param trainingScene the training scene's path; for a model of several scenes a summary
 *     ("general: 6 scenes")
 * @param trainingSceneSha256 the scene's content hash; for several, the SHA-256 of their hashes,
 *     one a line
 * @param trainingScenes the scenes of a model trained on several ARFFs ({@code train A.arff.gz
 *     B.arff.gz ...}), in the order given; {@code null} for a model of one scene (and for every
 *     model written before the field existed)
 * @param instancesNo instances labelled "no" in the training ARFF (before any subsampling)
 * @param instancesYes instances labelled "yes" in the training ARFF (before any subsampling)
 * @param crossValidation headline cross-validation figures (accuracy, kappa, precision, recall, f1, ...)
 * @param wekaVersion the Weka version that trained it
 * @param createdAt an ISO-8601 instant
 */
public record Provenance(String origin, String classifierClass, String classifierOptions, String trainingScene,
                         String trainingSceneSha256, List<TrainingScene> trainingScenes, Long instancesNo,
                         Long instancesYes, Map<String, Object> crossValidation, String wekaVersion, String createdAt) {
    /** Trained by lass (train, or a render that learned its model). */
    public static final String ORIGIN_TRAINED = "lass-trainer";
    /** Imported from the Weka Explorer ({@link ModelFile#importWekaModel}). */
    public static final String ORIGIN_IMPORTED = "weka-import";

    public Provenance {
        trainingScenes = trainingScenes == null ? null : List.copyOf(trainingScenes);
        crossValidation = crossValidation == null ? null : Collections.unmodifiableMap(new LinkedHashMap<>(crossValidation));
    }

    /**
     * The classifier as a summary names it: its simple class name, then its options when it has
     * any ({@code J48 -C 0.25 -M 2}); {@code unknown} when the class is not recorded.
     */
    public String classifierText() {
        if (classifierClass == null) {
            return "unknown";
        }
        String name = classifierClass.substring(classifierClass.lastIndexOf('.') + 1);
        return classifierOptions == null || classifierOptions.isBlank() ? name : name + " " + classifierOptions;
    }

    /**
     * One scene of a model trained on several: its path and content hash as its ARFF records them
     * (the ARFF's name when it records none), and its instance counts before sampling.
     */
    @JsonPropertyOrder({"scene", "sha256", "arff", "instancesNo", "instancesYes"})
    public record TrainingScene(String scene, String sha256, String arff, Long instancesNo, Long instancesYes) {
    }
}
