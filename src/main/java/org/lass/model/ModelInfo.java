package org.lass.model;

import com.fasterxml.jackson.annotation.JsonCreator;
import com.fasterxml.jackson.annotation.JsonInclude;
import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import com.fasterxml.jackson.annotation.JsonValue;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.io.JsonText;

/**
 * A model's metadata, the {@code info.json} of its file: the format version, the
 * {@linkplain ModelLabelSettings label settings} a render must match, and the model's
 * {@linkplain Provenance provenance}. The JSON is one flat object in a fixed order (as every lass
 * model file has written it, so old files load and re-saved files keep their bytes). Every field
 * except the format version may be {@code null} meaning "unknown" (a model imported from the Weka
 * Explorer, or a partial description handed to the trainer); {@link #unknownFields()} lists them.
 * Immutable; build with {@link #builder()} or {@link #toBuilder()}.
 */
public final class ModelInfo {
    /** Version of the lass model file layout; {@link ModelFile#load} refuses other versions. */
    public static final int FORMAT_VERSION = 1;

    private final int formatVersion;
    private final ModelLabelSettings labels;
    private final Provenance provenance;

    private ModelInfo(int formatVersion, ModelLabelSettings labels, Provenance provenance) {
        this.formatVersion = formatVersion;
        this.labels = labels;
        this.provenance = provenance;
    }

    public static Builder builder() {
        return new Builder();
    }

    public Builder toBuilder() {
        return new Builder().json(json());
    }

    public int formatVersion() {
        return formatVersion;
    }

    /** What the model's labels and decisions were made with: what a render must match. */
    public ModelLabelSettings labels() {
        return labels;
    }

    /** Where the model came from. */
    public Provenance provenance() {
        return provenance;
    }

    /** Names (as in the JSON) of the fields that are unknown. */
    public List<String> unknownFields() {
        List<String> unknown = new ArrayList<>();
        JsonText.toMap(this).forEach((k, v) -> {
            if (v == null) {
                unknown.add(k);
            }
        });
        return unknown;
    }

    /** The JSON written to {@code info.json}, indented. */
    public String toJson() {
        return JsonText.write(this);
    }

    /** The JSON on one line (ARFF comments). */
    public String toCompactJson() {
        return JsonText.writeCompact(this);
    }

    /** Reads what {@link #toJson()} wrote; throws {@link IllegalArgumentException} naming a bad field. */
    public static ModelInfo fromJson(String json) {
        return JsonText.read(json, ModelInfo.class);
    }

    /**
     * Fills this description's unknown fields from {@code other}; a field known in both with
     * different values is an error naming it (e.g. ARFF comments against command-line options).
     */
    public ModelInfo mergedWith(ModelInfo other, String thisName, String otherName) {
        if (other == null) {
            return this;
        }
        Map<String, Object> a = JsonText.toMap(this);
        Map<String, Object> b = JsonText.toMap(other);
        Map<String, Object> merged = new LinkedHashMap<>(a);
        for (Map.Entry<String, Object> e : b.entrySet()) {
            Object mine = a.get(e.getKey());
            Object theirs = e.getValue();
            if (mine == null) {
                merged.put(e.getKey(), theirs);
            } else if (theirs != null && !mine.equals(theirs) && !e.getKey().equals("formatVersion")
                && !e.getKey().equals("createdAt") && !e.getKey().equals("origin")) {
                throw new IllegalArgumentException(thisName + " says " + e.getKey() + " = " + mine + ", " + otherName
                    + " says " + theirs);
            }
        }
        return JsonText.fromMap(merged, ModelInfo.class);
    }

    @Override
    public String toString() {
        return "ModelInfo" + toCompactJson();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof ModelInfo other && toCompactJson().equals(other.toCompactJson());
    }

    @Override
    public int hashCode() {
        return toCompactJson().hashCode();
    }

    /** Jackson's way out: the flat JSON object. */
    @JsonValue
    private Json json() {
        ModelLabelSettings l = labels;
        Provenance p = provenance;
        return new Json(formatVersion, p.origin(), l.featureSet() == null ? null : l.featureSet().id(),
            l.labelKind() == null ? null : l.labelKind().id(), l.target() == null ? null : l.target().id(),
            l.aaMinDepth(), l.aaMaxDepth(), l.threshold(), l.recordedLevelScale(), l.cutoff(), l.recordedCutoffSpread(),
            p.classifierClass(), p.classifierOptions(), p.trainingScene(), p.trainingSceneSha256(), p.trainingScenes(),
            p.instancesNo(), p.instancesYes(), p.crossValidation(), p.wekaVersion(), p.createdAt());
    }

    /** Jackson's way in: the JSON fields, checked as {@link #fromJson} promises. */
    @JsonCreator(mode = JsonCreator.Mode.DELEGATING)
    private static ModelInfo fromJsonFields(Json json) {
        if (json.formatVersion() == null) {
            throw new IllegalArgumentException("metadata has no formatVersion");
        }
        ModelLabelSettings.checkRead(json.levelScale(), json.cutoff(), json.cutoffSpread());
        return new Builder().json(json).build();
    }

    /**
     * {@code info.json}'s fields, in its order: label settings and provenance interleaved as the
     * first model files wrote them; the fields added later are left out while unknown.
     */
    @JsonPropertyOrder({"formatVersion", "origin", "featureSet", "labelKind", "target", "aaMinDepth", "aaMaxDepth",
        "threshold", "levelScale", "cutoff", "cutoffSpread", "classifierClass", "classifierOptions", "trainingScene",
        "trainingSceneSha256", "trainingScenes", "instancesNo", "instancesYes", "crossValidation", "wekaVersion", "createdAt"})
    private record Json(Integer formatVersion, String origin, String featureSet, String labelKind, String target,
                        Integer aaMinDepth, Integer aaMaxDepth, Double threshold,
                        @JsonInclude(JsonInclude.Include.NON_NULL) Double levelScale,
                        @JsonInclude(JsonInclude.Include.NON_NULL) Double cutoff,
                        @JsonInclude(JsonInclude.Include.NON_NULL) Double cutoffSpread,
                        String classifierClass, String classifierOptions, String trainingScene, String trainingSceneSha256,
                        @JsonInclude(JsonInclude.Include.NON_NULL) List<Provenance.TrainingScene> trainingScenes,
                        Long instancesNo, Long instancesYes, Map<String, Object> crossValidation, String wekaVersion,
                        String createdAt) {
    }

    /** Builds a {@link ModelInfo}, label settings and provenance in one; unset fields stay unknown. */
    public static final class Builder {
        private FeatureSet featureSet;
        private LabelKind labelKind;
        private ModelTarget target;
        private Integer aaMinDepth;
        private Integer aaMaxDepth;
        private Double threshold;
        private Double levelScale;
        private Double cutoff;
        private Double cutoffSpread;
        private String classifierClass;
        private String classifierOptions;
        private String trainingScene;
        private String trainingSceneSha256;
        private List<Provenance.TrainingScene> trainingScenes;
        private Long instancesNo;
        private Long instancesYes;
        private Map<String, Object> crossValidation;
        private String wekaVersion;
        private int formatVersion = FORMAT_VERSION;
        private String createdAt;
        private String origin;

        private Builder() {
        }

        /** Every field from the JSON form (its names parsed). */
        private Builder json(Json j) {
            formatVersion = j.formatVersion();
            origin = j.origin();
            featureSet = j.featureSet() == null ? null : FeatureSet.parse(j.featureSet());
            labelKind = j.labelKind() == null ? null : LabelKind.parse(j.labelKind());
            target = j.target() == null ? null : ModelTarget.parse(j.target());
            aaMinDepth = j.aaMinDepth();
            aaMaxDepth = j.aaMaxDepth();
            threshold = j.threshold();
            levelScale = j.levelScale();
            cutoff = j.cutoff();
            cutoffSpread = j.cutoffSpread();
            classifierClass = j.classifierClass();
            classifierOptions = j.classifierOptions();
            trainingScene = j.trainingScene();
            trainingSceneSha256 = j.trainingSceneSha256();
            trainingScenes = j.trainingScenes();
            instancesNo = j.instancesNo();
            instancesYes = j.instancesYes();
            crossValidation = j.crossValidation();
            wekaVersion = j.wekaVersion();
            createdAt = j.createdAt();
            return this;
        }

        public Builder featureSet(FeatureSet v) {
            featureSet = v;
            return this;
        }

        public Builder labelKind(LabelKind v) {
            labelKind = v;
            return this;
        }

        public Builder target(ModelTarget v) {
            target = v;
            return this;
        }

        /** Sunflow's {@code aa min max} of the training render. */
        public Builder aaDepths(Integer min, Integer max) {
            aaMinDepth = min;
            aaMaxDepth = max;
            return this;
        }

        public Builder levelScale(Double v) {
            levelScale = v;
            return this;
        }

        /** The cutoff on P(refine) the model was made for, in [0, 1] (class models). */
        public Builder cutoff(Double v) {
            cutoff = v;
            return this;
        }

        /** The cutoff spread the model was made for, in [0, 1) (class models; null: none). */
        public Builder cutoffSpread(Double v) {
            cutoffSpread = v;
            return this;
        }

        public Builder threshold(Double v) {
            threshold = v;
            return this;
        }

        public Builder classifier(String className, String options) {
            classifierClass = className;
            classifierOptions = options;
            return this;
        }

        public Builder trainingScene(String path, String sha256) {
            trainingScene = path;
            trainingSceneSha256 = sha256;
            return this;
        }

        /** The scenes of a model trained on several ARFFs (null: one scene, see {@link #trainingScene}). */
        public Builder trainingScenes(List<Provenance.TrainingScene> scenes) {
            trainingScenes = scenes;
            return this;
        }

        public Builder instances(Long no, Long yes) {
            instancesNo = no;
            instancesYes = yes;
            return this;
        }

        public Builder crossValidation(Map<String, Object> v) {
            crossValidation = v;
            return this;
        }

        public Builder wekaVersion(String v) {
            wekaVersion = v;
            return this;
        }

        public Builder createdAt(String v) {
            createdAt = v;
            return this;
        }

        public Builder origin(String v) {
            origin = v;
            return this;
        }

        public ModelInfo build() {
            return new ModelInfo(formatVersion,
                new ModelLabelSettings(featureSet, labelKind, target, aaMinDepth, aaMaxDepth, threshold, levelScale, cutoff,
                    cutoffSpread),
                new Provenance(origin, classifierClass, classifierOptions, trainingScene, trainingSceneSha256,
                    trainingScenes, instancesNo, instancesYes, crossValidation, wekaVersion, createdAt));
        }
    }
}
