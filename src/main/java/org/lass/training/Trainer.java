package org.lass.training;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ForkJoinPool;
import java.util.stream.IntStream;
import java.util.zip.GZIPInputStream;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.model.ArffInfo;
import org.lass.model.AtomicFiles;
import org.lass.model.ConstantClassifier;
import org.lass.model.ModelFile;
import org.lass.model.ModelInfo;
import org.lass.model.ModelSizes;
import org.lass.model.ModelTarget;
import org.lass.model.WekaSchema;
import weka.classifiers.AbstractClassifier;
import weka.classifiers.Classifier;
import weka.classifiers.CostMatrix;
import weka.classifiers.bayes.NaiveBayes;
import weka.classifiers.meta.AdditiveRegression;
import weka.classifiers.meta.CostSensitiveClassifier;
import weka.classifiers.meta.LogitBoost;
import weka.classifiers.trees.J48;
import weka.classifiers.trees.M5P;
import weka.classifiers.trees.REPTree;
import weka.classifiers.trees.RandomForest;
import weka.core.Capabilities;
import weka.core.DenseInstance;
import weka.core.Instance;
import weka.core.Instances;
import weka.core.OptionHandler;
import weka.core.Utils;
import weka.core.WeightedInstancesHandler;
import weka.core.converters.ArffLoader;

/**
 * Trains a refine classifier from a lass ARFF: streams the ARFF with bounded memory (all
 * positives, a seeded reservoir sample of negatives, reweighted to their true total), optionally
 * chooses J48's size by cross-validation, cross-validates the final configuration with figures
 * weighted to the true class proportions, trains on all kept data and writes the model file and
 * its JSON report.
 *
 * <p>A score ARFF (target {@code label_score}, see {@link ModelTarget}) trains a regression of the
 * label score. Its loading keeps every node whose score exceeds {@value #SCORE_KEEP_FRACTION} of
 * the label threshold T (the informative ones) and a seeded reservoir sample of the rest, each
 * reweighted to its true total; its report gives cross-validated correlation, RMSE and MAE and,
 * at T, the classification figures of "predicted score >= T" against "score > T", comparable
 * with a class model's at its cutoff.
 */
public final class Trainer {
    /** The J48 defaults (-C 0.25 -M 2) the selection never exceeds in size. */
    public static final double DEFAULT_CONFIDENCE = 0.25;
    public static final int DEFAULT_MIN_LEAF = 2;
    /** Score ARFFs: nodes whose score exceeds this share of T are all kept; the rest are sampled. */
    public static final double SCORE_KEEP_FRACTION = 0.1;
    /** Score models: the report's cutoff table, as multiples of T. */
    static final double[] SCORE_CUTOFF_FACTORS = {0.25, 0.5, 1, 2, 4};

    private Trainer() {
    }

    /**
     * Trains and saves: the model at {@code modelOut}, the report at {@code <modelOut>.json}.
     *
     * @param partialInfo what the caller knows of the training render (label kind, depths,
     *     threshold, scene); may be {@code null}. Fields also in the ARFF's lass-info comment must agree.
     * @throws IllegalArgumentException for bad options, an ARFF that is not a lass ARFF or holds no
     *     instances, or metadata that contradicts the ARFF
     */
    public static TrainingResult trainFromArff(Path arff, Path modelOut, TrainerOptions opts, ModelInfo partialInfo)
        throws IOException {
        opts.validate();
        ForkJoinPool pool = new ForkJoinPool(opts.threads);
        try {
            return pool.submit(() -> {
                try {
                    return train(arff, modelOut, opts, partialInfo);
                } catch (IOException e) {
                    throw new UncheckedIOException(e);
                }
            }).get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IOException("training interrupted", e);
        } catch (ExecutionException e) {
            Throwable cause = original(e.getCause());
            if (cause instanceof IOException io) {
                throw io;
            }
            if (cause instanceof RuntimeException r) {
                throw r;
            }
            if (cause instanceof Error err) {
                throw err;
            }
            throw new IllegalStateException(cause);
        } finally {
            pool.shutdown();
        }
    }

    /** The exception thrown in the pool, without the wrappers added by ForkJoinTask and by us. */
    private static Throwable original(Throwable t) {
        while (t.getCause() != null && (t.getClass() == t.getCause().getClass() || t.getClass() == RuntimeException.class
            || t instanceof UncheckedIOException)) {
            t = t.getCause();
        }
        return t;
    }

    private static TrainingResult train(Path arff, Path modelOut, TrainerOptions opts, ModelInfo partialInfo)
        throws IOException {
        long start = System.nanoTime();
        List<String> warnings = new ArrayList<>();

        if (!Files.isRegularFile(arff)) {
            throw new IOException("ARFF file not found: " + arff);
        }
        ModelInfo fromArff = ArffInfo.read(arff);
        ModelInfo known = partialInfo == null ? fromArff : partialInfo.mergedWith(fromArff, "the caller", "the ARFF");
        ModelTarget target = targetOf(arff);
        if (known != null && known.target() != null && known.target() != target) {
            throw new IllegalArgumentException("the metadata says target " + known.target().id() + " but ARFF " + arff
                + " has the " + target.id() + " target '" + target.attributeName() + "'");
        }
        Spec spec = parseClassifier(opts.classifier, target);
        Labels labels = Labels.of(target, known, opts.balance, arff);
        LoadedData loaded = load(arff, opts.maxInstances, opts.seed, known == null ? null : known.featureSet(),
            labels.score() ? labels.threshold() : null, labels.levelScale());
        if (loaded.skippedMissingClass > 0) {
            warnings.add(loaded.skippedMissingClass + " instances without a class value were skipped");
        }

        Classifier finalModel;
        CvFigures cv = null;
        RegressionFigures regression = null;
        J48Selection selection = null;
        long trainMillis;
        Instances data = loaded.data;
        if (labels.score()) {
            long t0 = System.nanoTime();
            finalModel = build(spec.template, data, opts.balance, labels);
            trainMillis = (System.nanoTime() - t0) / 1_000_000;
            int folds = Math.min(opts.folds, data.numInstances());
            if (folds < opts.folds) {
                warnings.add("only " + data.numInstances() + " instances: " + folds + "-fold cross-validation");
            }
            if (folds >= 2) {
                ScoreCv both = crossValidateScore(spec.template, data, folds, opts.seed, opts.balance, labels);
                cv = both.classification();
                regression = both.regression();
                if (loaded.totalYes > 0 && cv.recall() == 0) {
                    warnings.add("the model predicts a score >= T = " + labels.threshold()
                        + " for none of the refine instances in cross-validation");
                }
            } else {
                warnings.add("too few instances for cross-validation");
            }
        } else if (loaded.totalYes == 0 || loaded.totalNo == 0) {
            boolean allYes = loaded.totalNo == 0;
            warnings.add("the training data hold only refine=" + (allYes ? "yes" : "no") + " instances"
                + (allYes ? "" : " (a flat scene?)") + ": the model " + (allYes ? "always" : "never")
                + " refines; no cross-validation");
            long t0 = System.nanoTime();
            finalModel = new ConstantClassifier(allYes ? 1 : 0);
            trainMillis = (System.nanoTime() - t0) / 1_000_000;
        } else {
            Classifier template = spec.template;
            long t0 = System.nanoTime();
            if (spec.plainJ48 && opts.selectJ48) {
                selection = selectJ48(data, opts);
                template = j48(selection.chosenConfidence(), selection.chosenMinLeaf());
                t0 = System.nanoTime();
                finalModel = build(template, data, opts.balance, labels);
                trainMillis = (System.nanoTime() - t0) / 1_000_000;
                selection = checkNotLargerThanDefault(selection, finalModel, data, opts);
                if (selection.note() != null && selection.note().startsWith("replaced")) {
                    template = j48(DEFAULT_CONFIDENCE, DEFAULT_MIN_LEAF);
                    t0 = System.nanoTime();
                    finalModel = build(template, data, opts.balance, labels);
                    trainMillis = (System.nanoTime() - t0) / 1_000_000;
                }
            } else {
                if (spec.plainJ48) {
                    // No grid: the fixed parameters measured on the bench (docs/design.md).
                    template = j48(FIXED_CONFIDENCE, FIXED_MIN_LEAF);
                }
                finalModel = build(template, data, opts.balance, labels);
                trainMillis = (System.nanoTime() - t0) / 1_000_000;
            }
            int folds = Math.min(opts.folds, data.numInstances());
            if (folds < opts.folds) {
                warnings.add("only " + data.numInstances() + " instances: " + folds + "-fold cross-validation");
            }
            if (folds >= 2) {
                cv = crossValidate(template, data, folds, opts.seed, opts.balance, labels, opts.cutoff, opts.cutoffs);
                if (cv.recall() == 0) {
                    warnings.add("the model finds none of the refine instances at cutoff " + opts.cutoff
                        + " in cross-validation");
                }
            } else {
                warnings.add("too few instances for cross-validation");
            }
        }

        Instances header = new Instances(data, 0);
        Map<String, Object> cvInfo = null;
        if (cv != null) {
            cvInfo = new LinkedHashMap<>();
            cvInfo.put("folds", cv.folds());
            cvInfo.put("cutoff", cv.cutoff());
            cvInfo.put("accuracy", cv.accuracy());
            cvInfo.put("kappa", cv.kappa());
            cvInfo.put("precision", cv.precision());
            cvInfo.put("recall", cv.recall());
            cvInfo.put("f1", cv.f1());
            cvInfo.put("neverRefineAccuracy", cv.neverRefineAccuracy());
            if (regression != null) {
                cvInfo.put("correlation", regression.correlation());
                cvInfo.put("rmse", regression.rmse());
                cvInfo.put("mae", regression.mae());
            }
        }
        ModelInfo base = known == null ? ModelInfo.builder().build() : known;
        ModelInfo info = base.toBuilder()
            .featureSet(loaded.featureSet)
            .target(target)
            .classifier(finalModel.getClass().getName(), ModelFile.options(finalModel))
            .instances(loaded.totalNo, loaded.totalYes)
            .crossValidation(cvInfo)
            .wekaVersion(weka.core.Version.VERSION)
            .createdAt(Instant.now().toString())
            .origin(ModelInfo.ORIGIN_TRAINED)
            .build();
        ModelFile model = ModelFile.of(finalModel, header, info).save(modelOut);
        Path reportPath = modelOut.resolveSibling(modelOut.getFileName() + ".json");
        long kept = loaded.keptNo + loaded.keptYes;
        TrainingReport report = new TrainingReport(arff.toString(), loaded.featureSet.id(), target.id(),
            labels.score() ? labels.threshold() : null, opts.toString(),
            finalModel.getClass().getName(), ModelFile.options(finalModel), loaded.totalNo, loaded.totalYes,
            loaded.keptNo, loaded.keptYes, loaded.skippedMissingClass, cv, regression, selection, modelSize(finalModel, header),
            trainMillis, kept / Math.max(trainMillis / 1000.0, 1e-3), (System.nanoTime() - start) / 1_000_000,
            List.copyOf(warnings), modelOut.toString(), reportPath.toString());
        writeAtomically(reportPath, report.toJsonText());
        return new TrainingResult(model, report);
    }

    // ---------------------------------------------------------------- fixed-parameter training

    /**
     * J48's fixed parameters when no selection runs: pruning confidence 0.25 (Weka's default) and
     * at least 25 (weighted) instances per leaf, the bench's J48 since the feature and model study
     * (docs/design.md: context features, class labels at T 0.05, level scale 2, 0.73x the samples
     * of Sunflow's contrast 0.1 at its PSNR), where the cross-validated C/M grid cost a minute per
     * model for no better curve.
     */
    public static final double FIXED_CONFIDENCE = 0.25;
    public static final int FIXED_MIN_LEAF = 25;

    /**
     * What {@link #trainFixed} made.
     *
     * @param model the trained model with its metadata (not saved)
     * @param data the kept instances and the true counts
     * @param constant whether the data held a single class and the model always or never refines
     * @param warnings what the caller should tell the user
     * @param trainMillis time to build the classifier (data preparation included)
     */
    public record FixedTraining(ModelFile model, LoadedData data, boolean constant, List<String> warnings,
                                long trainMillis) {
    }

    /**
     * Trains in seconds: no cross-validation and no selection grid. A plain {@code j48} gets
     * {@link #FIXED_CONFIDENCE} and {@link #FIXED_MIN_LEAF}; other specs their own (fixed) options.
     * Class data of a single class give a {@link ConstantClassifier} (never or always refine), as
     * {@link #trainFromArff} does.
     *
     * @param info what is known of the data: feature set and target (required), label kind,
     *     threshold T and level scale (required for a score target), depths, scene
     * @throws IllegalArgumentException for a bad classifier or balance, or a sample without instances
     */
    public static FixedTraining trainFixed(InstanceSample sample, String classifier, Balance balance, ModelInfo info) {
        long start = System.nanoTime();
        if (info.featureSet() == null || info.target() == null) {
            throw new IllegalArgumentException("fixed training needs the feature set and the target");
        }
        ModelTarget target = info.target();
        Spec spec = parseClassifier(classifier, target);
        Labels labels = Labels.of(target, info, balance, null);
        Instances structure = WekaSchema.header(FeatureSchema.of(info.featureSet()), target);
        LoadedData loaded = sample.toData(structure, info.featureSet(), "the training buckets");
        List<String> warnings = new ArrayList<>();
        Classifier model;
        boolean constant = false;
        if (!labels.score() && (loaded.totalYes == 0 || loaded.totalNo == 0)) {
            boolean allYes = loaded.totalNo == 0;
            warnings.add("the training data hold only refine=" + (allYes ? "yes" : "no") + " instances: the model "
                + (allYes ? "always" : "never") + " refines");
            model = new ConstantClassifier(allYes ? 1 : 0);
            constant = true;
        } else {
            Classifier template = spec.plainJ48 ? j48(FIXED_CONFIDENCE, FIXED_MIN_LEAF) : spec.template;
            model = build(template, loaded.data, balance, labels);
        }
        ModelInfo full = info.toBuilder()
            .classifier(model.getClass().getName(), ModelFile.options(model))
            .instances(loaded.totalNo, loaded.totalYes)
            .wekaVersion(weka.core.Version.VERSION)
            .createdAt(Instant.now().toString())
            .origin(ModelInfo.ORIGIN_TRAINED)
            .build();
        ModelFile file = ModelFile.of(model, structure, full);
        return new FixedTraining(file, loaded, constant, List.copyOf(warnings), (System.nanoTime() - start) / 1_000_000);
    }

    // ---------------------------------------------------------------- classifier specs

    /** A parsed classifier spec: an untrained, configured classifier. */
    public record Spec(Classifier template, boolean plainJ48, String text) {
    }

    /** Options of the short names when none are given: fixed, fast settings (no grid search). */
    static final String REPTREE_DEFAULTS = "-M 20";
    static final String FOREST_DEFAULTS = "-I 10 -depth 8 -M 20 -num-slots 1";
    static final String M5P_DEFAULTS = "-M 20";
    static final String BOOST_SCORE_DEFAULTS = "-S 0.5 -I 20 -W " + REPTree.class.getName() + " -- -M 20 -L 6";
    static final String BOOST_CLASS_DEFAULTS = "-I 20 -W " + REPTree.class.getName() + " -- -M 20 -L 6";

    /** As {@link #parseClassifier(String, ModelTarget)} for a class ARFF. */
    public static Spec parseClassifier(String spec) {
        return parseClassifier(spec, ModelTarget.CLASS);
    }

    /**
     * Parses a classifier for an ARFF with the given target: {@code j48}, {@code nb} (class),
     * {@code reptree}, {@code rf} (RandomForest; class or score), {@code m5p} (score),
     * {@code boost} (AdditiveRegression over REPTree for a score, LogitBoost over REPTree for a
     * class), each optionally followed by Weka options (without them: fixed fast defaults), or a
     * Weka class name with options.
     *
     * @throws IllegalArgumentException naming the unknown class, the bad options, or a classifier
     *     that cannot predict this target
     */
    public static Spec parseClassifier(String spec, ModelTarget target) {
        String[] parts;
        try {
            parts = Utils.splitOptions(spec.trim());
        } catch (Exception e) {
            throw new IllegalArgumentException("cannot parse classifier '" + spec + "': " + e.getMessage());
        }
        if (parts.length == 0) {
            throw new IllegalArgumentException("classifier must be given (" + NAMES + " or a Weka class name)");
        }
        String name = parts[0];
        String[] options = new String[parts.length - 1];
        System.arraycopy(parts, 1, options, 0, options.length);
        String lower = name.toLowerCase(java.util.Locale.ROOT);
        String className = switch (lower) {
            case "j48" -> J48.class.getName();
            case "nb", "naivebayes" -> NaiveBayes.class.getName();
            case "reptree" -> REPTree.class.getName();
            case "m5p" -> M5P.class.getName();
            case "rf", "randomforest" -> RandomForest.class.getName();
            case "boost" -> target == ModelTarget.SCORE ? AdditiveRegression.class.getName() : LogitBoost.class.getName();
            default -> name;
        };
        if (options.length == 0) {
            String defaults = switch (lower) {
                case "reptree" -> REPTREE_DEFAULTS;
                case "m5p" -> M5P_DEFAULTS;
                case "rf", "randomforest" -> FOREST_DEFAULTS;
                case "boost" -> target == ModelTarget.SCORE ? BOOST_SCORE_DEFAULTS : BOOST_CLASS_DEFAULTS;
                default -> "";
            };
            try {
                options = Utils.splitOptions(defaults);
            } catch (Exception e) {
                throw new IllegalStateException(e);
            }
        }
        Class<?> c;
        try {
            c = Class.forName(className);
        } catch (ClassNotFoundException | LinkageError e) {
            throw new IllegalArgumentException("unknown classifier '" + name + "' (expected " + NAMES + " or a Weka class name"
                + " such as weka.classifiers.trees.RandomForest)");
        }
        if (!Classifier.class.isAssignableFrom(c)) {
            throw new IllegalArgumentException("'" + className + "' is not a Weka classifier");
        }
        String optionText = String.join(" ", options);
        Classifier classifier;
        try {
            // Instantiated directly: Weka's forName would scan the class path for a matching scheme.
            classifier = (Classifier) c.getDeclaredConstructor().newInstance();
        } catch (ReflectiveOperationException | RuntimeException e) {
            throw new IllegalArgumentException("cannot create classifier " + className + ": " + e);
        }
        if (options.length > 0) {
            if (!(classifier instanceof OptionHandler handler)) {
                throw new IllegalArgumentException(className + " takes no options, got '" + optionText + "'");
            }
            try {
                String[] rest = options.clone();
                handler.setOptions(rest);
                Utils.checkForRemainingOptions(rest);
            } catch (Exception e) {
                throw new IllegalArgumentException("bad options for " + className + " '" + optionText + "': " + e.getMessage());
            }
        }
        checkTarget(classifier, name, target);
        boolean plainJ48 = c == J48.class && options.length == 0;
        return new Spec(classifier, plainJ48, spec.trim());
    }

    private static final String NAMES = "j48, nb, reptree, m5p, rf, boost";

    /** Refuses a classifier that cannot learn the target (Weka's capabilities say which class types it handles). */
    private static void checkTarget(Classifier classifier, String name, ModelTarget target) {
        Capabilities caps = classifier.getCapabilities();
        if (target == ModelTarget.SCORE && !caps.handles(Capabilities.Capability.NUMERIC_CLASS)) {
            throw new IllegalArgumentException("classifier '" + name + "' predicts a class, but this ARFF's target is the"
                + " numeric label score '" + WekaSchema.SCORE_NAME + "': use reptree, m5p, rf or boost, or write a class ARFF"
                + " (--target class)");
        }
        if (target == ModelTarget.CLASS && !caps.handles(Capabilities.Capability.NOMINAL_CLASS)) {
            throw new IllegalArgumentException("classifier '" + name + "' predicts a number, but this ARFF's target is the"
                + " class '" + FeatureSchema.CLASS_NAME + "': use j48, nb, reptree, rf or boost, or write a score ARFF"
                + " (--target score)");
        }
    }

    /**
     * The target of a lass ARFF, from its last attribute.
     *
     * @throws IllegalArgumentException when the file is not an ARFF or its last attribute is no lass target
     */
    public static ModelTarget targetOf(Path arff) throws IOException {
        try (InputStream in = open(arff)) {
            ArffLoader loader = new ArffLoader();
            Instances structure;
            try {
                loader.setSource(in);
                structure = loader.getStructure();
            } catch (IOException | RuntimeException e) {
                throw new IllegalArgumentException("not an ARFF file: " + arff + " (" + e.getMessage() + ")");
            }
            ModelTarget target = ModelTarget.of(structure);
            if (target == null) {
                FeatureSet set = WekaSchema.featureSetOf(structure);
                throw new IllegalArgumentException("ARFF " + arff + " is not a lass ARFF: " + WekaSchema.firstMismatch(structure,
                    FeatureSchema.of(set == null ? FeatureSet.PAPER : set)));
            }
            return target;
        }
    }

    /**
     * How the trainer reads an instance's label: the class, or "score > T" for score ARFFs; and
     * the label kind for error weights.
     */
    record Labels(ModelTarget target, double threshold, LabelKind kind, double levelScale) {
        static final Labels CLASS = new Labels(ModelTarget.CLASS, Double.NaN, null, 1.0);

        static Labels of(ModelTarget target, ModelInfo known, Balance balance, Path arff) {
            Double threshold = known == null ? null : known.threshold();
            LabelKind kind = known == null ? null : known.labelKind();
            double scale = known == null ? org.lass.features.LabelRule.PAPER_LEVEL_SCALE : known.levelScale();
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

    static J48 j48(double confidence, int minLeaf) {
        J48 j = new J48();
        j.setConfidenceFactor((float) confidence);
        j.setMinNumObj(minLeaf);
        return j;
    }

    // ---------------------------------------------------------------- loading

    /** The kept instances (weights: how many true instances each stands for) and the true counts. */
    public record LoadedData(Instances data, FeatureSet featureSet, long totalNo, long totalYes, long keptNo,
                             long keptYes, long skippedMissingClass) {
    }

    /**
     * Streams a lass ARFF ({@code .gz} too) keeping at most {@code maxInstances}: every positive
     * (unless positives alone exceed the limit) and a seeded uniform sample of negatives. Kept
     * instances of a subsampled class carry weight (class total / kept of that class).
     *
     * @param expected the feature set the caller expects, or {@code null} to take the ARFF's
     */
    public static LoadedData load(Path arff, int maxInstances, long seed, FeatureSet expected) throws IOException {
        return load(arff, maxInstances, seed, expected, null, 1.0);
    }

    /** As {@link #load(Path, int, long, FeatureSet, Double, double)} with one threshold for every level. */
    public static LoadedData load(Path arff, int maxInstances, long seed, FeatureSet expected, Double threshold)
        throws IOException {
        return load(arff, maxInstances, seed, expected, threshold, 1.0);
    }

    /**
     * As {@link #load(Path, int, long, FeatureSet)}; for a score ARFF ({@code threshold} = its label
     * threshold T, required) the kept stratum is the nodes with score above
     * {@link #SCORE_KEEP_FRACTION} T, the sampled one the rest, and the counts are of score > T;
     * T is scaled by {@code levelScale^level} (feature 0) as the label rule does.
     */
    public static LoadedData load(Path arff, int maxInstances, long seed, FeatureSet expected, Double threshold,
                                  double levelScale) throws IOException {
        if (!Files.isRegularFile(arff)) {
            throw new IOException("ARFF file not found: " + arff);
        }
        InstanceSample sample = null;
        Instances structure;
        FeatureSet set;
        try (InputStream in = open(arff)) {
            ArffLoader loader = new ArffLoader();
            try {
                loader.setSource(in);
                structure = loader.getStructure();
            } catch (IOException | RuntimeException e) {
                throw new IllegalArgumentException("not an ARFF file: " + arff + " (" + e.getMessage() + ")");
            }
            set = expected != null ? expected : WekaSchema.featureSetOf(structure);
            if (set == null) {
                throw new IllegalArgumentException("ARFF " + arff + " is not a lass ARFF (relation '"
                    + structure.relationName() + "'): " + WekaSchema.firstMismatch(structure, FeatureSchema.of(FeatureSet.PAPER)));
            }
            String mismatch = WekaSchema.firstMismatch(structure, FeatureSchema.of(set));
            if (mismatch != null) {
                throw new IllegalArgumentException("ARFF " + arff + " does not fit the " + set.id() + " feature set: " + mismatch);
            }
            structure.setClassIndex(structure.numAttributes() - 1);
            boolean score = structure.classAttribute().isNumeric();
            if (score && threshold == null) {
                throw new IllegalArgumentException("score ARFF " + arff + " needs its label threshold T to be loaded");
            }
            sample = new InstanceSample(maxInstances, seed, score, threshold, levelScale);
            Instance row;
            try {
                while ((row = loader.getNextInstance(structure)) != null) {
                    sample.offer(row.toDoubleArray());
                }
            } catch (IOException | RuntimeException e) {
                throw new IllegalArgumentException("bad data in ARFF " + arff + ": " + e.getMessage());
            }
        }
        return sample.toData(structure, set, "ARFF " + arff);
    }

    private static InputStream open(Path file) throws IOException {
        InputStream in = new java.io.BufferedInputStream(Files.newInputStream(file), 1 << 16);
        return file.getFileName().toString().endsWith(".gz") ? new GZIPInputStream(in, 1 << 16) : in;
    }

    // ---------------------------------------------------------------- training and CV

    /** Trains a fresh copy of {@code template} on class data with the given class balance. */
    public static Classifier build(Classifier template, Instances data, Balance balance) {
        return build(template, data, balance, Labels.CLASS);
    }

    static Classifier build(Classifier template, Instances data, Balance balance, Labels labels) {
        try {
            Instances train = reweighted(data, balance, labels);
            Classifier c = AbstractClassifier.makeCopy(template);
            if (balance == Balance.COST && !labels.score()) {
                double[] totals = classWeights(data, labels);
                CostMatrix costs = new CostMatrix(2);
                costs.setCell(0, 1, 1.0);
                costs.setCell(1, 0, totals[1] > 0 ? totals[0] / totals[1] : 1.0);
                CostSensitiveClassifier wrapper = new CostSensitiveClassifier();
                wrapper.setClassifier(c);
                wrapper.setCostMatrix(costs);
                wrapper.setMinimizeExpectedCost(false);
                c = wrapper;
            }
            if (!(c instanceof WeightedInstancesHandler) && !unitWeights(train)) {
                // Weka's way for learners that ignore weights (M5P): a seeded resample in proportion to them.
                train = train.resampleWithWeights(new Random(RESAMPLE_SEED));
            }
            c.buildClassifier(train);
            return c;
        } catch (Exception e) {
            throw new IllegalArgumentException("training " + template.getClass().getName() + " failed: " + e.getMessage(), e);
        }
    }

    private static final long RESAMPLE_SEED = 1;

    private static boolean unitWeights(Instances data) {
        for (int i = 0; i < data.numInstances(); i++) {
            if (data.instance(i).weight() != 1.0) {
                return false;
            }
        }
        return true;
    }

    /** Total weight per class (index 0 = no, 1 = yes). */
    static double[] classWeights(Instances data) {
        return classWeights(data, Labels.CLASS);
    }

    static double[] classWeights(Instances data, Labels labels) {
        double[] w = new double[2];
        for (int i = 0; i < data.numInstances(); i++) {
            Instance x = data.instance(i);
            w[labels.yes(x) ? 1 : 0] += x.weight();
        }
        return w;
    }

    /**
     * A copy whose weights sum to the number of instances (so J48's minimum leaf size keeps its
     * meaning); with {@link Balance#WEIGHT} each class then carries half of it.
     */
    static Instances reweighted(Instances data, Balance balance) {
        return reweighted(data, balance, Labels.CLASS);
    }

    /**
     * As {@link #reweighted(Instances, Balance)}; for score data "the classes" are score > T and the
     * rest; with {@link Balance#ERROR} each instance's weight is multiplied by its normalised
     * error weight ({@link ErrorWeights}) before the total is rescaled.
     */
    static Instances reweighted(Instances data, Balance balance, Labels labels) {
        if (balance == Balance.ERROR) {
            int n = data.numInstances();
            double[] raw = new double[n];
            double[] base = new double[n];
            for (int i = 0; i < n; i++) {
                Instance x = data.instance(i);
                raw[i] = ErrorWeights.raw(labels.kind(), x.value(0), x.classValue());
                base[i] = x.weight();
            }
            double[] error = ErrorWeights.normalised(raw, base);
            double total = 0;
            for (int i = 0; i < n; i++) {
                total += base[i] * error[i];
            }
            Instances copy = new Instances(data, n);
            for (int i = 0; i < n; i++) {
                copy.add(new DenseInstance(base[i] * error[i] * n / total, data.instance(i).toDoubleArray()));
            }
            return copy;
        }
        double[] w = classWeights(data, labels);
        double n = data.numInstances();
        double[] factor = new double[2];
        if (balance == Balance.WEIGHT && w[0] > 0 && w[1] > 0) {
            factor[0] = n / (2 * w[0]);
            factor[1] = n / (2 * w[1]);
        } else {
            factor[0] = factor[1] = n / (w[0] + w[1]);
        }
        Instances copy = new Instances(data, data.numInstances());
        for (int i = 0; i < data.numInstances(); i++) {
            Instance x = data.instance(i);
            DenseInstance y = new DenseInstance(x.weight() * factor[labels.yes(x) ? 1 : 0], x.toDoubleArray());
            copy.add(y);
        }
        return copy;
    }

    /**
     * Seeded, stratified k-fold cross-validation; each fold is trained with the balance and
     * evaluated with the data's own weights (the true class proportions).
     */
    public static CvFigures crossValidate(Classifier template, Instances data, int folds, long seed, Balance balance,
                                          double cutoff, double[] cutoffs) {
        return crossValidate(template, data, folds, seed, balance, Labels.CLASS, cutoff, cutoffs);
    }

    /** Out-of-fold figures of a score model: the regression, and the classification "predicted >= T" against "score > T". */
    record ScoreCv(RegressionFigures regression, CvFigures classification) {
    }

    /**
     * Seeded k-fold cross-validation of a score model (folds are not stratified: the class is
     * numeric); each fold trains with the balance and is evaluated with the data's own weights.
     */
    static ScoreCv crossValidateScore(Classifier template, Instances data, int folds, long seed, Balance balance,
                                      Labels labels) {
        double[][] out = outOfFold(template, data, folds, seed, balance, labels);
        int n = out[0].length;
        boolean[] refine = new boolean[n];
        for (int i = 0; i < n; i++) {
            refine[i] = out[1][i] > labels.threshold();
        }
        double[] cutoffs = new double[SCORE_CUTOFF_FACTORS.length];
        for (int i = 0; i < cutoffs.length; i++) {
            cutoffs[i] = SCORE_CUTOFF_FACTORS[i] * labels.threshold();
        }
        return new ScoreCv(RegressionFigures.of(folds, out[0], out[1], out[2]),
            CvFigures.of(folds, out[0], refine, out[2], labels.threshold(), cutoffs));
    }

    /** Predictions (P(yes) or the score), actual targets and weights of every instance, out of fold, in fold order. */
    private static double[][] outOfFold(Classifier template, Instances data, int folds, long seed, Balance balance,
                                        Labels labels) {
        Instances shuffled = new Instances(data);
        shuffled.randomize(new Random(seed));
        if (!labels.score()) {
            shuffled.stratify(folds);
        }
        double[][][] perFold = new double[folds][][];
        IntStream.range(0, folds).parallel().forEach(fold -> {
            Instances train = shuffled.trainCV(folds, fold);
            Instances test = shuffled.testCV(folds, fold);
            Classifier c = build(template, train, balance, labels);
            double[][] out = new double[3][test.numInstances()];
            for (int i = 0; i < test.numInstances(); i++) {
                Instance x = test.instance(i);
                try {
                    out[0][i] = labels.score() ? c.classifyInstance(x) : c.distributionForInstance(x)[1];
                } catch (Exception e) {
                    throw new IllegalStateException("classifier failed during cross-validation: " + e.getMessage(), e);
                }
                out[1][i] = x.classValue();
                if (labels.score()) {
                    // Scores relative to their level's threshold factor, so one T and one set of cutoffs apply.
                    double f = labels.levelFactor(x.value(0));
                    out[0][i] /= f;
                    out[1][i] /= f;
                }
                out[2][i] = x.weight();
            }
            perFold[fold] = out;
        });
        int n = shuffled.numInstances();
        double[][] joined = new double[3][n];
        int at = 0;
        for (double[][] fold : perFold) {
            for (int i = 0; i < fold[0].length; i++, at++) {
                for (int k = 0; k < 3; k++) {
                    joined[k][at] = fold[k][i];
                }
            }
        }
        return joined;
    }

    static CvFigures crossValidate(Classifier template, Instances data, int folds, long seed, Balance balance,
                                   Labels labels, double cutoff, double[] cutoffs) {
        double[][] out = outOfFold(template, data, folds, seed, balance, labels);
        int n = out[0].length;
        boolean[] refine = new boolean[n];
        for (int i = 0; i < n; i++) {
            refine[i] = out[1][i] == 1;
        }
        return CvFigures.of(folds, out[0], refine, out[2], cutoff, cutoffs);
    }

    // ---------------------------------------------------------------- J48 selection

    /** Cross-validates the J48 grid (and the default) on a subsample and picks the smallest good tree. */
    public static J48Selection selectJ48(Instances data, TrainerOptions opts) {
        Instances sample = subsample(data, opts.gridMaxInstances, new Random(opts.seed));
        int folds = Math.min(opts.gridFolds, sample.numInstances());
        List<double[]> points = new ArrayList<>();
        for (double c : opts.gridConfidence) {
            for (int m : opts.gridMinLeaf) {
                points.add(new double[] {c, m});
            }
        }
        boolean hasDefault = points.stream().anyMatch(p -> p[0] == DEFAULT_CONFIDENCE && p[1] == DEFAULT_MIN_LEAF);
        if (!hasDefault) {
            points.add(new double[] {DEFAULT_CONFIDENCE, DEFAULT_MIN_LEAF});
        }
        J48Selection.Row[] evaluated = new J48Selection.Row[points.size()];
        IntStream.range(0, points.size()).parallel().forEach(i -> {
            double[] p = points.get(i);
            J48 template = j48(p[0], (int) p[1]);
            CvFigures f = crossValidate(template, sample, folds, opts.seed, opts.balance, opts.cutoff, new double[0]);
            J48 tree = treeOf(build(template, sample, opts.balance));
            evaluated[i] = new J48Selection.Row(p[0], (int) p[1], f.f1(), (int) tree.measureTreeSize(),
                (int) tree.measureNumLeaves());
        });
        List<J48Selection.Row> rows = List.of(evaluated);
        J48Selection.Row defaultRow = null;
        double best = -1;
        for (J48Selection.Row row : rows) {
            best = Math.max(best, row.f1());
            if (row.confidence() == DEFAULT_CONFIDENCE && row.minLeaf() == DEFAULT_MIN_LEAF) {
                defaultRow = row;
            }
        }
        J48Selection.Row chosen = null;
        for (J48Selection.Row r : rows) {
            if (r.treeSize() > defaultRow.treeSize() || r.f1() < best - opts.f1Tolerance) {
                continue;
            }
            if (chosen == null || r.treeSize() < chosen.treeSize()
                || (r.treeSize() == chosen.treeSize() && r.f1() > chosen.f1())) {
                chosen = r;
            }
        }
        String note = null;
        if (chosen == null) {
            // Every tree within tolerance of the best is larger than the default: take the best of the rest.
            for (J48Selection.Row r : rows) {
                if (r.treeSize() <= defaultRow.treeSize() && (chosen == null || r.f1() > chosen.f1())) {
                    chosen = r;
                }
            }
            note = "the best F1 needs a tree larger than the default; chose the best tree no larger than it";
        }
        return new J48Selection(List.copyOf(rows), sample.numInstances(), folds, opts.f1Tolerance, best,
            chosen.confidence(), chosen.minLeaf(), chosen.treeSize(), defaultRow.treeSize(), note);
    }

    /** Measures the final tree against the default trained on the same data; replaces a larger choice by the default. */
    private static J48Selection checkNotLargerThanDefault(J48Selection s, Classifier finalModel, Instances data,
                                                          TrainerOptions opts) {
        J48 chosen = treeOf(finalModel);
        int chosenSize = (int) chosen.measureTreeSize();
        int defaultSize = chosenSize;
        boolean isDefault = s.chosenConfidence() == DEFAULT_CONFIDENCE && s.chosenMinLeaf() == DEFAULT_MIN_LEAF;
        if (!isDefault) {
            defaultSize = (int) treeOf(build(j48(DEFAULT_CONFIDENCE, DEFAULT_MIN_LEAF), data, opts.balance)).measureTreeSize();
        }
        String note = s.note();
        double confidence = s.chosenConfidence();
        int minLeaf = s.chosenMinLeaf();
        if (chosenSize > defaultSize) {
            note = "replaced C=" + confidence + " M=" + minLeaf + " (tree size " + chosenSize
                + " on all data) by the default, which is smaller there";
            confidence = DEFAULT_CONFIDENCE;
            minLeaf = DEFAULT_MIN_LEAF;
            chosenSize = defaultSize;
        }
        return new J48Selection(s.rows(), s.instances(), s.folds(), s.tolerance(), s.bestF1(), confidence, minLeaf,
            chosenSize, defaultSize, note);
    }

    static J48 treeOf(Classifier c) {
        if (c instanceof CostSensitiveClassifier cost) {
            c = cost.getClassifier();
        }
        return (J48) c;
    }

    /** At most {@code max} instances: positives first (up to half), negatives fill the rest; weights keep class totals. */
    static Instances subsample(Instances data, int max, Random random) {
        if (data.numInstances() <= max) {
            return data;
        }
        List<Instance> yes = new ArrayList<>();
        List<Instance> no = new ArrayList<>();
        for (int i = 0; i < data.numInstances(); i++) {
            (data.instance(i).classValue() == 1 ? yes : no).add(data.instance(i));
        }
        Collections.shuffle(yes, random);
        Collections.shuffle(no, random);
        int keepYes = Math.min(yes.size(), Math.max(max / 2, max - no.size()));
        int keepNo = Math.min(no.size(), max - keepYes);
        double[] totals = classWeights(data);
        Instances out = new Instances(data, max);
        addScaled(out, yes.subList(0, keepYes), totals[1]);
        addScaled(out, no.subList(0, keepNo), totals[0]);
        return out;
    }

    private static void addScaled(Instances out, List<Instance> kept, double classTotal) {
        double keptTotal = 0;
        for (Instance x : kept) {
            keptTotal += x.weight();
        }
        double scale = keptTotal > 0 ? classTotal / keptTotal : 1;
        for (Instance x : kept) {
            out.add(new DenseInstance(x.weight() * scale, x.toDoubleArray()));
        }
    }

    // ---------------------------------------------------------------- reporting

    /**
     * Size of a model. J48: {@code leaves} and {@code treeSize} (nodes). NaiveBayes with normal
     * estimators: {@code parameters} = per class and feature a mean and a standard deviation, one
     * shared precision per feature, and one prior per class. Constant: one parameter. REPTree,
     * RandomForest, AdditiveRegression, M5P: see {@link ModelSizes#trees}. All:
     * {@code serializedBytes}.
     */
    public static Map<String, Object> modelSize(Classifier c, Instances header) {
        Map<String, Object> m = new LinkedHashMap<>();
        if (c instanceof CostSensitiveClassifier cost) {
            c = cost.getClassifier();
        }
        if (c instanceof J48 j) {
            m.put("leaves", (long) j.measureNumLeaves());
            m.put("treeSize", (long) j.measureTreeSize());
        } else if (c instanceof NaiveBayes nb && !nb.getUseKernelEstimator() && !nb.getUseSupervisedDiscretization()) {
            int features = header.numAttributes() - 1;
            int classes = header.numClasses();
            m.put("parameters", (long) (classes * features * 2 + features + classes));
        } else if (c instanceof ConstantClassifier) {
            m.put("parameters", 1L);
        } else {
            Map<String, Object> trees = ModelSizes.trees(c, header);
            if (trees.isEmpty()) {
                m.put("size", "not measured for " + c.getClass().getSimpleName());
            }
            m.putAll(trees);
        }
        m.put("serializedBytes", ModelSizes.serializedBytes(c));
        return m;
    }

    private static void writeAtomically(Path target, String text) throws IOException {
        AtomicFiles.writeString(target, text, "training report");
    }
}
