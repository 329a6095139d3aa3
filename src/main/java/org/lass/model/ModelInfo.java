package org.lass.model;

import com.fasterxml.jackson.annotation.JsonAutoDetect;
import com.fasterxml.jackson.annotation.JsonCreator;
import com.fasterxml.jackson.annotation.JsonIgnore;
import com.fasterxml.jackson.annotation.JsonInclude;
import com.fasterxml.jackson.annotation.JsonProperty;
import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.io.JsonText;

/**
 * Provenance of a model: what it was trained on and how. Every field except the format version
 * may be {@code null} meaning "unknown" (a model imported from the Weka Explorer, or a partial
 * description handed to the trainer); {@link #unknownFields()} lists them. Immutable; build with
 * {@link #builder()} or {@link #toBuilder()}.
 */
@JsonAutoDetect(fieldVisibility = JsonAutoDetect.Visibility.ANY, getterVisibility = JsonAutoDetect.Visibility.NONE,
    isGetterVisibility = JsonAutoDetect.Visibility.NONE)
@JsonPropertyOrder({"formatVersion", "origin", "featureSet", "labelKind", "target", "aaMinDepth", "aaMaxDepth",
    "threshold", "levelScale", "cutoff", "cutoffSpread", "classifierClass", "classifierOptions", "trainingScene",
    "trainingSceneSha256", "trainingScenes", "instancesNo", "instancesYes", "crossValidation", "wekaVersion", "createdAt"})
public final class ModelInfo {
    /** Version of the lass model file layout; {@link ModelFile#load} refuses other versions. */
    public static final int FORMAT_VERSION = 1;

    /** How the model came to be. */
    public static final String ORIGIN_TRAINED = "lass-trainer";
    public static final String ORIGIN_IMPORTED = "weka-import";

    @JsonIgnore
    private final FeatureSet featureSet;
    @JsonIgnore
    private final LabelKind labelKind;
    @JsonIgnore
    private final ModelTarget target;
    private final Integer aaMinDepth;
    private final Integer aaMaxDepth;
    private final Double threshold;
    @JsonInclude(JsonInclude.Include.NON_NULL)
    private final Double levelScale;
    @JsonInclude(JsonInclude.Include.NON_NULL)
    private final Double cutoff;
    @JsonInclude(JsonInclude.Include.NON_NULL)
    private final Double cutoffSpread;
    private final String classifierClass;
    private final String classifierOptions;
    private final String trainingScene;
    private final String trainingSceneSha256;
    @JsonInclude(JsonInclude.Include.NON_NULL)
    private final List<TrainingScene> trainingScenes;
    private final Long instancesNo;
    private final Long instancesYes;
    private final Map<String, Object> crossValidation;
    private final String wekaVersion;
    private final int formatVersion;
    private final String createdAt;
    private final String origin;

    private ModelInfo(Builder b) {
        featureSet = b.featureSet;
        labelKind = b.labelKind;
        target = b.target;
        aaMinDepth = b.aaMinDepth;
        aaMaxDepth = b.aaMaxDepth;
        threshold = b.threshold;
        levelScale = b.levelScale;
        cutoff = b.cutoff;
        cutoffSpread = b.cutoffSpread;
        classifierClass = b.classifierClass;
        classifierOptions = b.classifierOptions;
        trainingScene = b.trainingScene;
        trainingSceneSha256 = b.trainingSceneSha256;
        trainingScenes = b.trainingScenes == null ? null : List.copyOf(b.trainingScenes);
        instancesNo = b.instancesNo;
        instancesYes = b.instancesYes;
        crossValidation = b.crossValidation == null ? null : java.util.Collections.unmodifiableMap(new LinkedHashMap<>(b.crossValidation));
        wekaVersion = b.wekaVersion;
        formatVersion = b.formatVersion;
        createdAt = b.createdAt;
        origin = b.origin;
    }

    public static Builder builder() {
        return new Builder();
    }

    public Builder toBuilder() {
        Builder b = new Builder();
        b.featureSet = featureSet;
        b.labelKind = labelKind;
        b.target = target;
        b.aaMinDepth = aaMinDepth;
        b.aaMaxDepth = aaMaxDepth;
        b.threshold = threshold;
        b.levelScale = levelScale;
        b.cutoff = cutoff;
        b.cutoffSpread = cutoffSpread;
        b.classifierClass = classifierClass;
        b.classifierOptions = classifierOptions;
        b.trainingScene = trainingScene;
        b.trainingSceneSha256 = trainingSceneSha256;
        b.trainingScenes = trainingScenes;
        b.instancesNo = instancesNo;
        b.instancesYes = instancesYes;
        b.crossValidation = crossValidation;
        b.wekaVersion = wekaVersion;
        b.formatVersion = formatVersion;
        b.createdAt = createdAt;
        b.origin = origin;
        return b;
    }

    public FeatureSet featureSet() {
        return featureSet;
    }

    public LabelKind labelKind() {
        return labelKind;
    }

    /**
     * What the model predicts: the class (P(refine)) or the label score. Model files written before
     * the field existed hold class models; {@link ModelFile#load} fills it from the header.
     */
    public ModelTarget target() {
        return target;
    }

    /** Sunflow's {@code aa} minimum depth of the training render. */
    public Integer aaMinDepth() {
        return aaMinDepth;
    }

    /** Sunflow's {@code aa} maximum depth D of the training render. */
    public Integer aaMaxDepth() {
        return aaMaxDepth;
    }

    /** Label threshold T. */
    public Double threshold() {
        return threshold;
    }

    /**
     * The label threshold's factor per level ({@link org.lass.features.LabelRule}): 1 (the paper's
     * one threshold) for models written before the field existed and for imported models.
     */
    public double levelScale() {
        return levelScale == null ? org.lass.features.LabelRule.PAPER_LEVEL_SCALE : levelScale;
    }

    /**
     * The cutoff the model was made for (P(refine), or for a score model the level-0 score
     * threshold): a render that learned its model records the one it rendered with, and
     * {@code --adaptive} uses it when no {@code --cutoff} is given. Null for models trained by
     * {@code train} (0.5 applies, or a score model's label threshold).
     */
    public Double cutoff() {
        return cutoff;
    }

    /**
     * The cutoff spread the model was made for ({@link org.lass.sampling.LearnedPolicy}): 0 for
     * models without one (written before the field existed, trained by {@code train}, imported).
     */
    public double cutoffSpread() {
        return cutoffSpread == null ? 0 : cutoffSpread;
    }

    public String classifierClass() {
        return classifierClass;
    }

    public String classifierOptions() {
        return classifierOptions;
    }

    public String trainingScene() {
        return trainingScene;
    }

    public String trainingSceneSha256() {
        return trainingSceneSha256;
    }

    /**
     * The scenes of a model trained on several ARFFs ({@code train A.arff.gz B.arff.gz ...}), in the
     * order given; {@code null} for a model of one scene (and for every model written before the
     * field existed). Such a model's {@link #trainingScene()} is a summary ("general: 6 scenes") and
     * its {@link #trainingSceneSha256()} the SHA-256 of the scenes' hashes, one a line.
     */
    public List<TrainingScene> trainingScenes() {
        return trainingScenes;
    }

    /**
     * One scene of a model trained on several: its path and content hash as its ARFF records them
     * (the ARFF's name when it records none), and its instance counts before sampling.
     */
    @JsonPropertyOrder({"scene", "sha256", "arff", "instancesNo", "instancesYes"})
    public record TrainingScene(String scene, String sha256, String arff, Long instancesNo, Long instancesYes) {
    }

    /** Instances labelled "no" in the training ARFF (before any subsampling). */
    public Long instancesNo() {
        return instancesNo;
    }

    /** Instances labelled "yes" in the training ARFF (before any subsampling). */
    public Long instancesYes() {
        return instancesYes;
    }

    /** Headline cross-validation figures (accuracy, kappa, precision, recall, f1, ...). */
    public Map<String, Object> crossValidation() {
        return crossValidation;
    }

    public String wekaVersion() {
        return wekaVersion;
    }

    public int formatVersion() {
        return formatVersion;
    }

    /** ISO-8601 instant. */
    public String createdAt() {
        return createdAt;
    }

    /** {@link #ORIGIN_TRAINED} or {@link #ORIGIN_IMPORTED}. */
    public String origin() {
        return origin;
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

    @JsonProperty("featureSet")
    private String featureSetId() {
        return featureSet == null ? null : featureSet.id();
    }

    @JsonProperty("labelKind")
    private String labelKindId() {
        return labelKind == null ? null : labelKind.id();
    }

    @JsonProperty("target")
    private String targetId() {
        return target == null ? null : target.id();
    }

    /** Jackson's way in: the JSON fields, checked as {@link #fromJson} promises. */
    @JsonCreator
    private static ModelInfo fromFields(@JsonProperty("formatVersion") Integer formatVersion,
                                        @JsonProperty("origin") String origin,
                                        @JsonProperty("featureSet") String featureSet,
                                        @JsonProperty("labelKind") String labelKind,
                                        @JsonProperty("target") String target,
                                        @JsonProperty("aaMinDepth") Integer aaMinDepth,
                                        @JsonProperty("aaMaxDepth") Integer aaMaxDepth,
                                        @JsonProperty("threshold") Double threshold,
                                        @JsonProperty("levelScale") Double levelScale,
                                        @JsonProperty("cutoff") Double cutoff,
                                        @JsonProperty("cutoffSpread") Double cutoffSpread,
                                        @JsonProperty("classifierClass") String classifierClass,
                                        @JsonProperty("classifierOptions") String classifierOptions,
                                        @JsonProperty("trainingScene") String trainingScene,
                                        @JsonProperty("trainingSceneSha256") String trainingSceneSha256,
                                        @JsonProperty("trainingScenes") List<TrainingScene> trainingScenes,
                                        @JsonProperty("instancesNo") Long instancesNo,
                                        @JsonProperty("instancesYes") Long instancesYes,
                                        @JsonProperty("crossValidation") Map<String, Object> crossValidation,
                                        @JsonProperty("wekaVersion") String wekaVersion,
                                        @JsonProperty("createdAt") String createdAt) {
        if (formatVersion == null) {
            throw new IllegalArgumentException("metadata has no formatVersion");
        }
        if (levelScale != null && !(levelScale > 0 && Double.isFinite(levelScale))) {
            throw new IllegalArgumentException("metadata field levelScale is not a positive number");
        }
        if (cutoff != null && !(cutoff >= 0 && cutoff <= 1)) {
            throw new IllegalArgumentException("metadata field cutoff is not a number in [0, 1]");
        }
        if (cutoffSpread != null && !(cutoffSpread >= 0 && cutoffSpread < 1)) {
            throw new IllegalArgumentException("metadata field cutoffSpread is not a number in [0, 1)");
        }
        Builder b = new Builder();
        b.formatVersion = formatVersion;
        b.origin = origin;
        b.featureSet = featureSet == null ? null : FeatureSet.parse(featureSet);
        b.labelKind = labelKind == null ? null : LabelKind.parse(labelKind);
        b.target = target == null ? null : ModelTarget.parse(target);
        b.aaMinDepth = aaMinDepth;
        b.aaMaxDepth = aaMaxDepth;
        b.threshold = threshold;
        b.levelScale = levelScale;
        b.cutoff = cutoff;
        b.cutoffSpread = cutoffSpread;
        b.classifierClass = classifierClass;
        b.classifierOptions = classifierOptions;
        b.trainingScene = trainingScene;
        b.trainingSceneSha256 = trainingSceneSha256;
        b.trainingScenes = trainingScenes;
        b.instancesNo = instancesNo;
        b.instancesYes = instancesYes;
        b.crossValidation = crossValidation;
        b.wekaVersion = wekaVersion;
        b.createdAt = createdAt;
        return b.build();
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

    /** Builds a {@link ModelInfo}; unset fields stay unknown. */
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
        private List<TrainingScene> trainingScenes;
        private Long instancesNo;
        private Long instancesYes;
        private Map<String, Object> crossValidation;
        private String wekaVersion;
        private int formatVersion = FORMAT_VERSION;
        private String createdAt;
        private String origin;

        private Builder() {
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
        public Builder trainingScenes(List<TrainingScene> scenes) {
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
            return new ModelInfo(this);
        }
    }
}
