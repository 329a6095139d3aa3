package org.lass.training;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.time.Instant;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ForkJoinPool;
import org.lass.io.AtomicFile;
import org.lass.features.FeatureSchema;
import org.lass.model.ArffInfo;
import org.lass.model.ConstantClassifier;
import org.lass.model.ModelFile;
import org.lass.model.ModelInfo;
import org.lass.model.Provenance;
import org.lass.model.ModelSizes;
import org.lass.model.ModelTarget;
import org.lass.model.WekaSchema;
import weka.classifiers.Classifier;
import weka.classifiers.trees.J48;
import weka.core.Instances;

/**
 * Trains a refine classifier from a lass ARFF: streams the ARFF with bounded memory (all
 * positives, a seeded reservoir sample of negatives, reweighted to their true total), optionally
 * chooses J48's size by cross-validation, cross-validates the final configuration with figures
 * weighted to the true class proportions, trains on all kept data and writes the model file and
 * its JSON report.
 *
 * <p>A score ARFF (target {@code label_score}, see {@link ModelTarget}) trains a regression of the
 * label score. Its loading keeps every node whose score exceeds {@value ArffSample#SCORE_KEEP_FRACTION} of
 * the label threshold T (the informative ones) and a seeded reservoir sample of the rest, each
 * reweighted to its true total; its report gives cross-validated correlation, RMSE and MAE and,
 * at T, the classification figures of "predicted score >= T" against "score > T", comparable
 * with a class model's at its cutoff.
 *
 * <p>This class runs the steps; each lives beside it: {@link ClassifierSpec} (what to train),
 * {@link ArffSample} (bounded loading), {@link BalancedBuild} (class balance),
 * {@link CrossValidation} (the figures) and {@link J48Selector} (J48's size).
 */
public final class Trainer {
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
        return trainFromArffs(List.of(arff), modelOut, opts, partialInfo);
    }

    /**
     * As {@link #trainFromArff}, from one or more ARFFs trained as one model ({@link ArffSet}: they
     * must agree in attributes and model metadata; each gets an even share of the instance limit
     * and an equal share of the weight). One ARFF trains exactly as {@link #trainFromArff} does.
     */
    public static TrainingResult trainFromArffs(List<Path> arffs, Path modelOut, TrainerOptions opts,
                                                ModelInfo partialInfo) throws IOException {
        opts.validate();
        ArffSet.requireFiles(arffs);
        ForkJoinPool pool = new ForkJoinPool(opts.threads);
        try {
            return pool.submit(() -> {
                try {
                    return train(arffs, modelOut, opts, partialInfo);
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

    private static TrainingResult train(List<Path> arffs, Path modelOut, TrainerOptions opts, ModelInfo partialInfo)
        throws IOException {
        long start = System.nanoTime();
        List<String> warnings = new ArrayList<>();

        boolean several = arffs.size() > 1;
        if (several) {
            String mismatch = ArffSet.firstMismatch(arffs);
            if (mismatch != null) {
                throw new IllegalArgumentException(mismatch);
            }
        }
        Path arff = arffs.get(0);
        ModelInfo fromArff = ArffInfo.read(arff);
        ModelInfo known = partialInfo == null ? fromArff : partialInfo.mergedWith(fromArff, "the caller", "the ARFF");
        ModelTarget target = ArffSample.targetOf(arff);
        if (known != null && known.labels().target() != null && known.labels().target() != target) {
            throw new IllegalArgumentException("the metadata says target " + known.labels().target().id()
                + " but ARFF " + arff + " has the " + target.id() + " target '" + target.attributeName() + "'");
        }
        ClassifierSpec spec = ClassifierSpec.parse(opts.classifier, target);
        Labels labels = Labels.of(target, known, opts.balance, arff);
        LoadedData loaded;
        List<ArffSet.Part> parts = null;
        if (several) {
            ArffSet.Merged merged = ArffSet.load(arffs, opts.maxInstances, opts.seed,
                known == null ? null : known.labels().featureSet(), labels.score() ? labels.threshold() : null,
                labels.levelScale());
            loaded = merged.data();
            parts = merged.parts();
            ModelInfo scenes = merged.info();
            known = (known == null ? ModelInfo.builder().build() : known).toBuilder()
                .trainingScene(scenes.provenance().trainingScene(), scenes.provenance().trainingSceneSha256())
                .trainingScenes(scenes.provenance().trainingScenes()).build();
        } else {
            loaded = ArffSample.load(arff, opts.maxInstances, opts.seed,
                known == null ? null : known.labels().featureSet(),
                labels.score() ? labels.threshold() : null, labels.levelScale());
        }
        if (loaded.skippedMissingClass() > 0) {
            warnings.add(loaded.skippedMissingClass() + " instances without a class value were skipped");
        }

        Classifier finalModel;
        CvFigures cv = null;
        RegressionFigures regression = null;
        J48Selection selection = null;
        long trainMillis;
        Instances data = loaded.data();
        if (labels.score()) {
            long t0 = System.nanoTime();
            finalModel = BalancedBuild.build(spec.template(), data, opts.balance, labels);
            trainMillis = (System.nanoTime() - t0) / 1_000_000;
            int folds = Math.min(opts.folds, data.numInstances());
            if (opts.crossValidate && folds < opts.folds) {
                warnings.add("only " + data.numInstances() + " instances: " + folds + "-fold cross-validation");
            }
            if (!opts.crossValidate) {
                // A plain fit: the figures are behind --report.
            } else if (folds >= 2) {
                CrossValidation.ScoreCv both = CrossValidation.crossValidateScore(spec.template(), data, folds, opts.seed, opts.balance, labels);
                cv = both.classification();
                regression = both.regression();
                if (loaded.totalYes() > 0 && cv.recall() == 0) {
                    warnings.add("the model predicts a score >= T = " + labels.threshold()
                        + " for none of the refine instances in cross-validation");
                }
            } else {
                warnings.add("too few instances for cross-validation");
            }
        } else if (loaded.totalYes() == 0 || loaded.totalNo() == 0) {
            boolean allYes = loaded.totalNo() == 0;
            warnings.add("the training data hold only refine=" + (allYes ? "yes" : "no") + " instances"
                + (allYes ? "" : " (a flat scene?)") + ": the model " + (allYes ? "always" : "never")
                + " refines; no cross-validation");
            long t0 = System.nanoTime();
            finalModel = new ConstantClassifier(allYes ? 1 : 0);
            trainMillis = (System.nanoTime() - t0) / 1_000_000;
        } else {
            Classifier template = spec.template();
            long t0 = System.nanoTime();
            if (spec.plainJ48() && opts.selectJ48) {
                selection = J48Selector.selectJ48(data, opts);
                template = ClassifierSpec.j48(selection.chosenConfidence(), selection.chosenMinLeaf());
                t0 = System.nanoTime();
                finalModel = BalancedBuild.build(template, data, opts.balance, labels);
                trainMillis = (System.nanoTime() - t0) / 1_000_000;
                selection = J48Selector.checkNotLargerThanDefault(selection, finalModel, data, opts);
                if (selection.note() != null && selection.note().startsWith("replaced")) {
                    template = ClassifierSpec.j48(J48Selector.DEFAULT_CONFIDENCE, J48Selector.DEFAULT_MIN_LEAF);
                    t0 = System.nanoTime();
                    finalModel = BalancedBuild.build(template, data, opts.balance, labels);
                    trainMillis = (System.nanoTime() - t0) / 1_000_000;
                }
            } else {
                if (spec.plainJ48()) {
                    // No grid: the fixed parameters measured on the bench (docs/lab-notebook.md).
                    template = ClassifierSpec.j48(FIXED_CONFIDENCE, FIXED_MIN_LEAF);
                }
                finalModel = BalancedBuild.build(template, data, opts.balance, labels);
                trainMillis = (System.nanoTime() - t0) / 1_000_000;
            }
            // The J48 selection cross-validates by nature, so its report keeps the figures.
            boolean crossValidate = opts.crossValidate || selection != null;
            int folds = Math.min(opts.folds, data.numInstances());
            if (crossValidate && folds < opts.folds) {
                warnings.add("only " + data.numInstances() + " instances: " + folds + "-fold cross-validation");
            }
            if (!crossValidate) {
                // A plain fit: the figures are behind --report.
            } else if (folds >= 2) {
                cv = CrossValidation.crossValidate(template, data, folds, opts.seed, opts.balance, labels, opts.cutoff, opts.cutoffs);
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
            .featureSet(loaded.featureSet())
            .target(target)
            .classifier(finalModel.getClass().getName(), ModelFile.options(finalModel))
            .instances(loaded.totalNo(), loaded.totalYes())
            .crossValidation(cvInfo)
            .wekaVersion(weka.core.Version.VERSION)
            .createdAt(Instant.now().toString())
            .origin(Provenance.ORIGIN_TRAINED)
            .build();
        ModelFile model = ModelFile.of(finalModel, header, info).save(modelOut);
        Path reportPath = modelOut.resolveSibling(modelOut.getFileName() + ".json");
        long kept = loaded.keptNo() + loaded.keptYes();
        List<TrainingReport.Input> inputs = null;
        if (parts != null) {
            inputs = new ArrayList<>();
            for (ArffSet.Part p : parts) {
                LoadedData d = p.data();
                inputs.add(new TrainingReport.Input(p.arff().toString(), p.scene(), d.totalNo(), d.totalYes(), d.keptNo(),
                    d.keptYes(), p.weightShare()));
            }
        }
        String arffNames = String.join(", ", arffs.stream().map(Path::toString).toList());
        TrainingReport report = new TrainingReport(arffNames, inputs, loaded.featureSet().id(), target.id(),
            labels.score() ? labels.threshold() : null, opts.toString(),
            finalModel.getClass().getName(), ModelFile.options(finalModel), loaded.totalNo(), loaded.totalYes(),
            loaded.keptNo(), loaded.keptYes(), loaded.skippedMissingClass(), cv, regression, selection, ModelSizes.of(finalModel, header),
            trainMillis, kept / Math.max(trainMillis / 1000.0, 1e-3), (System.nanoTime() - start) / 1_000_000,
            List.copyOf(warnings), modelOut.toString(), reportPath.toString());
        AtomicFile.writeString(reportPath, report.toJsonText(), "training report");
        return new TrainingResult(model, report);
    }

    // ---------------------------------------------------------------- fixed-parameter training

    /**
     * J48's fixed parameters when no selection runs: pruning confidence 0.25 (Weka's default) and
     * at least 25 (weighted) instances per leaf, the bench's J48 since the feature and model study
     * (docs/lab-notebook.md: context features, class labels at T 0.05, level scale 2, 0.73x the samples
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
        if (info.labels().featureSet() == null || info.labels().target() == null) {
            throw new IllegalArgumentException("fixed training needs the feature set and the target");
        }
        ModelTarget target = info.labels().target();
        ClassifierSpec spec = ClassifierSpec.parse(classifier, target);
        Labels labels = Labels.of(target, info, balance, null);
        Instances structure = WekaSchema.header(FeatureSchema.of(info.labels().featureSet()), target);
        LoadedData loaded = sample.toData(structure, info.labels().featureSet(), "the training patches");
        List<String> warnings = new ArrayList<>();
        Classifier model;
        boolean constant = false;
        if (!labels.score() && (loaded.totalYes() == 0 || loaded.totalNo() == 0)) {
            boolean allYes = loaded.totalNo() == 0;
            warnings.add("the training data hold only refine=" + (allYes ? "yes" : "no") + " instances: the model "
                + (allYes ? "always" : "never") + " refines");
            model = new ConstantClassifier(allYes ? 1 : 0);
            constant = true;
        } else {
            Classifier template = spec.plainJ48() ? ClassifierSpec.j48(FIXED_CONFIDENCE, FIXED_MIN_LEAF) : spec.template();
            model = BalancedBuild.build(template, loaded.data(), balance, labels);
        }
        ModelInfo full = info.toBuilder()
            .classifier(model.getClass().getName(), ModelFile.options(model))
            .instances(loaded.totalNo(), loaded.totalYes())
            .wekaVersion(weka.core.Version.VERSION)
            .createdAt(Instant.now().toString())
            .origin(Provenance.ORIGIN_TRAINED)
            .build();
        ModelFile file = ModelFile.of(model, structure, full);
        return new FixedTraining(file, loaded, constant, List.copyOf(warnings), (System.nanoTime() - start) / 1_000_000);
    }
}
