package org.lass.training;

import com.fasterxml.jackson.annotation.JsonIgnore;
import com.fasterxml.jackson.annotation.JsonInclude;
import com.fasterxml.jackson.annotation.JsonProperty;
import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.lass.io.JsonText;

/**
 * What the trainer did and how good the model is. {@link #toJsonText()} is written beside the model
 * as {@code <model>.json}; {@link #toText()} is printed.
 *
 * @param inputs the ARFFs of a model trained on several (each scene's counts and weight share), else {@code null}
 * @param target {@code class} or {@code score} (what the model predicts)
 * @param threshold the label threshold T of a score model (its classification figures are at T), else {@code null}
 * @param countsNo instances labelled "no" in the ARFF
 * @param countsYes instances labelled "yes" in the ARFF
 * @param keptNo negatives kept after subsampling (each standing for {@code countsNo / keptNo})
 * @param keptYes positives kept (all, unless they alone exceed the limit)
 * @param cv cross-validation of the final configuration, {@code null} for single-class data; for a
 *     score model the classification "predicted score >= T" against "score > T"
 * @param regression cross-validated regression figures of a score model, else {@code null}
 * @param selection J48 selection, or {@code null} when it did not run
 * @param modelSize size measures of the final model (J48: leaves and tree size; NaiveBayes: parameters)
 * @param trainMillis time to build the final model on the kept data
 */
@JsonPropertyOrder({"arff", "inputs", "featureSet", "target", "threshold", "options", "classifierClass", "classifierOptions",
    "instances", "crossValidation", "regression", "j48Selection", "modelSize", "trainMillis", "instancesPerSecond",
    "totalMillis", "warnings", "model", "report"})
public record TrainingReport(String arff, @JsonInclude(JsonInclude.Include.NON_NULL) List<Input> inputs, String featureSet, String target, Double threshold, String options,
                             String classifierClass, String classifierOptions, @JsonIgnore long countsNo,
                             @JsonIgnore long countsYes, @JsonIgnore long keptNo, @JsonIgnore long keptYes,
                             @JsonIgnore long skippedMissingClass, @JsonProperty("crossValidation") CvFigures cv,
                             RegressionFigures regression, @JsonProperty("j48Selection") J48Selection selection,
                             Map<String, Object> modelSize, long trainMillis, double instancesPerSecond,
                             long totalMillis, List<String> warnings, @JsonProperty("model") String modelPath,
                             @JsonProperty("report") String reportPath) {

    /** One ARFF of several: its scene, its counts before and after sampling, the share of the weight it carries. */
    @JsonPropertyOrder({"arff", "scene", "no", "yes", "keptNo", "keptYes", "weightShare"})
    public record Input(String arff, String scene, long no, long yes, long keptNo, long keptYes, double weightShare) {
    }

    /** The instance counts as the JSON groups them. */
    @JsonPropertyOrder({"no", "yes", "keptNo", "keptYes", "skippedMissingClass"})
    public record Counts(long no, long yes, long keptNo, long keptYes, long skippedMissingClass) {
    }

    @JsonProperty("instances")
    public Counts counts() {
        return new Counts(countsNo, countsYes, keptNo, keptYes, skippedMissingClass);
    }

    /** The report as indented JSON text. */
    public String toJsonText() {
        return JsonText.write(this) + "\n";
    }

    /** The printed form. */
    public String toText() {
        StringBuilder b = new StringBuilder();
        b.append("Training data  ").append(arff).append(" (").append(featureSet).append(" features, target ").append(target)
            .append(threshold == null ? "" : ", label threshold T = " + trim(threshold)).append(")\n");
        if (inputs != null) {
            for (Input in : inputs) {
                b.append(String.format(Locale.ROOT, "  scene        %s: no %,d  yes %,d, kept %,d, weight share %.3f%n",
                    in.scene(), in.no(), in.yes(), in.keptNo() + in.keptYes(), in.weightShare()));
            }
        }
        b.append(String.format(Locale.ROOT, "  instances    no %,d  yes %,d  (refine share %.2f%%)%n", countsNo, countsYes,
            100.0 * countsYes / Math.max(1, countsNo + countsYes)));
        if (keptNo != countsNo || keptYes != countsYes) {
            b.append(String.format(Locale.ROOT, "  kept         no %,d  yes %,d  (%s subsampled and reweighted)%n",
                keptNo, keptYes, threshold == null ? "negatives" : "nodes with score below T/10"));
        }
        if (skippedMissingClass > 0) {
            b.append(String.format(Locale.ROOT, "  skipped      %,d instances without a class value%n", skippedMissingClass));
        }
        b.append("Classifier     ").append(classifierClass).append(' ').append(classifierOptions).append('\n');
        b.append("Options        ").append(options).append('\n');
        if (selection != null) {
            b.append(String.format(Locale.ROOT,
                "J48 selection  %d grid points, %d-fold CV on %,d instances: best F1 %.4f, chose C=%s M=%d"
                    + " (tree size %d; default C=0.25 M=2: %d)%n",
                selection.rows().size(), selection.folds(), selection.instances(), selection.bestF1(),
                trim(selection.chosenConfidence()), selection.chosenMinLeaf(), selection.chosenTreeSize(),
                selection.defaultTreeSize()));
            if (selection.note() != null) {
                b.append("  note         ").append(selection.note()).append('\n');
            }
        }
        if (regression != null) {
            b.append(String.format(Locale.ROOT, "Cross-validation (%d folds, regression of the label score)%n",
                regression.folds()));
            b.append(String.format(Locale.ROOT, "  correlation %.4f  RMSE %.5g  MAE %.5g  (mean score %.5g, predicted %.5g)%n",
                regression.correlation(), regression.rmse(), regression.mae(), regression.meanActual(),
                regression.meanPredicted()));
        }
        if (cv != null) {
            b.append(String.format(Locale.ROOT, regression != null
                    ? "Cross-validation (%d folds, refine when predicted score >= %s = T)%n"
                    : "Cross-validation (%d folds, refine when P(refine) >= %s)%n", cv.folds(), trim(cv.cutoff())));
            b.append(String.format(Locale.ROOT, "  refine class precision %.4f  recall %.4f  F1 %.4f  kappa %.4f%n",
                cv.precision(), cv.recall(), cv.f1(), cv.kappa()));
            b.append(String.format(Locale.ROOT,
                "  accuracy %.2f%%, but a model that never refines scores %.2f%% accuracy here:"
                    + " accuracy alone hides the class imbalance%n", 100 * cv.accuracy(), 100 * cv.neverRefineAccuracy()));
            b.append("  confusion (weighted to the true class totals)   predicted no   predicted yes\n");
            b.append(String.format(Locale.ROOT, "    actual no  %30.1f %15.1f%n", cv.confusion()[0][0], cv.confusion()[0][1]));
            b.append(String.format(Locale.ROOT, "    actual yes %30.1f %15.1f%n", cv.confusion()[1][0], cv.confusion()[1][1]));
            b.append(regression != null ? "  score cutoff  precision  recall  nodes refined\n"
                : "  cutoff  precision  recall  nodes refined\n");
            for (CvFigures.AtCutoff a : cv.byCutoff()) {
                b.append(String.format(Locale.ROOT, regression != null ? "  %12s  %9.4f  %6.4f  %12.2f%%%n"
                    : "  %6s  %9.4f  %6.4f  %12.2f%%%n", trim(a.cutoff()), a.precision(),
                    a.recall(), 100 * a.refinedShare()));
            }
        }
        b.append("Model size     ");
        modelSize.forEach((k, v) -> b.append(k).append(' ').append(v).append("  "));
        b.append('\n');
        b.append(String.format(Locale.ROOT, "Time           train %d ms (%,.0f instances/s), total %d ms%n", trainMillis,
            instancesPerSecond, totalMillis));
        for (String w : warnings) {
            b.append("WARNING: ").append(w).append('\n');
        }
        if (modelPath != null) {
            b.append("Model          ").append(modelPath).append('\n');
            b.append("Report         ").append(reportPath).append('\n');
        }
        return b.toString();
    }

    private static String trim(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
    }
}
