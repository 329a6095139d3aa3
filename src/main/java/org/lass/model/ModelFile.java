package org.lass.model;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import weka.classifiers.Classifier;
import weka.core.Instances;
import weka.core.OptionHandler;
import weka.core.Utils;

/**
 * A lass model file: a zip holding {@value #ENTRY_MODEL} (the Java-serialized Weka classifier),
 * {@value #ENTRY_HEADER} (the ARFF header it was trained on, no data) and {@value #ENTRY_INFO}
 * (the {@link ModelInfo} as JSON, human-readable). Loading checks the header against the
 * declared feature set, so a model that loads can be queried with that set's features.
 *
 * <p>Deserialization runs the classes named in {@code model.ser}: load only model files you trust,
 * as you would a scene script.
 */
public final class ModelFile {
    public static final String ENTRY_MODEL = "model.ser";
    public static final String ENTRY_HEADER = "header.arff";
    public static final String ENTRY_INFO = "info.json";

    /** Largest uncompressed {@value #ENTRY_INFO} read (metadata is a few kilobytes). */
    static final long MAX_INFO_BYTES = 1L << 20;
    /** Largest uncompressed {@value #ENTRY_HEADER} read (an ARFF header of at most a few dozen attributes). */
    static final long MAX_HEADER_BYTES = 4L << 20;
    /** Largest uncompressed {@value #ENTRY_MODEL} read, the serialization filter's byte limit. */
    static final long MAX_MODEL_BYTES = SafeObjects.MAX_BYTES;

    private final Classifier classifier;
    private final Instances header;
    private final ModelInfo info;
    private final Path path;

    private ModelFile(Classifier classifier, Instances header, ModelInfo info, Path path) {
        this.classifier = classifier;
        this.header = header;
        this.info = info;
        this.path = path;
    }

    /**
     * A model from a trained classifier, its training header and its metadata.
     *
     * @throws IllegalArgumentException when the feature set is unknown or the header does not fit it
     */
    public static ModelFile of(Classifier classifier, Instances header, ModelInfo info) {
        Objects.requireNonNull(classifier, "classifier");
        if (info.labels().featureSet() == null) {
            throw new IllegalArgumentException("model metadata must name the feature set");
        }
        Instances h = new Instances(header, 0);
        WekaSchema.check(h, FeatureSchema.of(info.labels().featureSet()));
        return new ModelFile(classifier, h, withTarget(info, h, "model metadata"), null);
    }

    public Classifier classifier() {
        return classifier;
    }

    /** The training header (0 instances, class index set). */
    public Instances header() {
        return new Instances(header, 0);
    }

    public ModelInfo info() {
        return info;
    }

    /** The label settings of its metadata: what a render must match to use it. */
    public ModelLabelSettings labels() {
        return info.labels();
    }

    public FeatureSchema schema() {
        return FeatureSchema.of(info.labels().featureSet());
    }

    /** Where the model was loaded from or last saved to, or {@code null}. */
    public Path path() {
        return path;
    }

    /** Writes the model atomically (temp file in the same folder, then a rename) and returns it bound to {@code target}. */
    public ModelFile save(Path target) throws IOException {
        ModelArchive.write(target, classifier, header, info);
        return new ModelFile(classifier, header, info, target);
    }

    /**
     * Reads a lass model file.
     *
     * @throws ModelFileException for a missing file, a file that is not a lass model (random
     *     bytes, truncated, entries missing), an unknown format version, or a header that lacks
     *     the class attribute or does not fit the declared feature set
     */
    public static ModelFile load(Path file) throws ModelFileException {
        ModelArchive.Contents contents = ModelArchive.read(file);
        return new ModelFile(contents.classifier(), contents.header(), contents.info(), file);
    }

    /**
     * The metadata with its target filled from the header (files written before the field existed
     * hold class models and say nothing); a target contradicting the header is an error.
     */
    static ModelInfo withTarget(ModelInfo info, Instances header, String what) {
        ModelTarget fromHeader = ModelTarget.of(header);
        if (info.labels().target() == null) {
            return info.toBuilder().target(fromHeader).build();
        }
        if (info.labels().target() != fromHeader) {
            throw new IllegalArgumentException(what + " says target " + info.labels().target().id()
                + " but its header's last attribute is '" + header.attribute(header.numAttributes() - 1).name()
                + "' (target " + fromHeader.id() + ")");
        }
        return info;
    }

    /** What the model predicts (class or score), from its header. */
    public ModelTarget target() {
        return info.labels().target();
    }

    /**
     * Every way this model does not fit a render with Sunflow's {@code aa minDepth maxDepth}, the
     * given feature set and (when not {@code null}) label kind and threshold. Metadata unknown in
     * the model (imported models) is not compared.
     */
    public List<String> fitProblems(int minDepth, int maxDepth, FeatureSet featureSet, LabelKind labelKind, Double threshold) {
        return ModelFit.problems(info.labels(), minDepth, maxDepth, featureSet, labelKind, threshold);
    }

    /** Throws {@link ModelMismatchException} naming each item of {@link #fitProblems}. */
    public void checkFits(int minDepth, int maxDepth, FeatureSet featureSet, LabelKind labelKind, Double threshold) {
        List<String> problems = fitProblems(minDepth, maxDepth, featureSet, labelKind, threshold);
        if (!problems.isEmpty()) {
            throw new ModelMismatchException(path == null ? "(unsaved)" : path.toString(), problems);
        }
    }

    /**
     * A query back end for the classifier: with {@code preferCompiled}, compiled with Janino where
     * {@link QueryBackends} can (J48, REPTree, RandomForest, AdditiveRegression over REPTrees, a
     * constant), else Weka's own; a score model's back end predicts the score.
     */
    public RefineClassifier backend(boolean preferCompiled) {
        return QueryBackends.of(classifier, header, preferCompiled);
    }

    /**
     * Wraps a model saved by the Weka Explorer ({@code SerializationHelper}: the classifier, then
     * usually its header) trained on a lass ARFF. The ARFF's header must fit a lass feature set and
     * equal the model's header; metadata written by lass into the ARFF's comments is kept,
     * instance counts are taken from the ARFF, the rest is marked unknown.
     */
    public static ModelFile importWekaModel(Path wekaModel, Path arff) throws IOException {
        return WekaImport.importWekaModel(wekaModel, arff);
    }

    /** The classifier's options as one command-line string, or "" when it has none. */
    public static String options(Classifier classifier) {
        return classifier instanceof OptionHandler h ? Utils.joinOptions(h.getOptions()) : "";
    }
}
