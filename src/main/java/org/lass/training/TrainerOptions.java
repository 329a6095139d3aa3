package org.lass.training;

import java.util.Arrays;

/**
 * Settings of {@link Trainer}, with defaults. Set the public fields, then call {@link #validate()}
 * (the trainer calls it too). The defaults a user can set from the command line are
 * {@link RenderDefaults}'s; the ones only the trainer knows (the report's cutoffs, the J48 selection
 * grid, the threads) are kept here, once.
 *
 * <p>One type per concern: this is the trainer's own, complete and mutable settings; a render's
 * (null for "the mode's default") are {@code render.TrainingSettings}, and the flags
 * ({@code flags.TrainingFlags}) fill those; {@code render.Checks#trainerOptions} makes one of these
 * from them with the command line's messages.
 */
public final class TrainerOptions {
    /**
     * Classifier, as {@link ClassifierSpec} parses it: a short name ({@code j48}, {@code nb},
     * {@code reptree}, {@code m5p}, {@code rf}, {@code boost}), optionally followed by Weka options
     * ({@code j48 -C 0.1 -M 5}), or a Weka class name with options
     * ({@code weka.classifiers.trees.RandomForest -I 50}).
     */
    public String classifier = RenderDefaults.TRAIN_CLASSIFIER;
    /**
     * For a plain {@code j48} (no options): choose pruning confidence and min leaf size by CV (smallest
     * tree within {@link #f1Tolerance} of the best F1). True here, but the command line sets it only
     * with {@code --select}: {@code render --train} and {@code train} use the fixed
     * {@link Trainer#FIXED_CONFIDENCE} and {@link Trainer#FIXED_MIN_LEAF} by default.
     */
    public boolean selectJ48 = true;
    /**
     * Whether to cross-validate the final configuration for the report's figures (a J48 selection
     * always does). {@code lass train} sets it only with {@code --report}.
     */
    public boolean crossValidate = true;
    /** Cross-validation folds (at least 2). */
    public int folds = RenderDefaults.FOLDS;
    /** Seed for subsampling and cross-validation; same seed, same figures. */
    public long seed = RenderDefaults.SEED;
    /** Largest number of instances kept in memory; above it all positives and a seeded random subset of negatives are kept. */
    public int maxInstances = RenderDefaults.TRAIN_MAX_INSTANCES;
    /** Class balance for training: none, weight, cost or error (evaluation always uses the true class proportions). */
    public Balance balance = RenderDefaults.BALANCE;
    /** Cutoffs on P(refine) at which the report gives precision and recall of the refine class. */
    public double[] cutoffs = {0.1, 0.2, 0.3, 0.5, 0.7};
    /** The cutoff of the headline figures (accuracy, kappa, precision, recall, F1, confusion matrix): refine when P(refine) >= cutoff. */
    public double cutoff = RenderDefaults.CUTOFF;
    /** The J48 selection's default {@link #f1Tolerance}. */
    public static final double DEFAULT_F1_TOLERANCE = 0.002;
    /** J48 selection: a tree's refine-class F1 may be this much below the best and still be chosen (0.002 = 0.2 points). */
    public double f1Tolerance = DEFAULT_F1_TOLERANCE;
    /** J48 selection grid: pruning confidences (J48 -C, each in (0, 0.5]). */
    public double[] gridConfidence = {0.05, 0.1, 0.25, 0.5};
    /** J48 selection grid: minimum instances per leaf (J48 -M, each at least 1). */
    public int[] gridMinLeaf = {2, 5, 10, 25, 50, 100};
    /** J48 selection runs on a subsample of at most this many instances. */
    public int gridMaxInstances = 10_000;
    /** Cross-validation folds of the J48 selection. */
    public int gridFolds = 3;
    /** Threads for cross-validation folds and grid points (results do not depend on it). */
    public int threads = Math.max(1, Runtime.getRuntime().availableProcessors());

    /** Throws {@link IllegalArgumentException} naming the first bad setting. */
    public TrainerOptions validate() {
        if (classifier == null || classifier.isBlank()) {
            throw new IllegalArgumentException("classifier must be given (j48, nb or a Weka class name)");
        }
        if (folds < 2) {
            throw new IllegalArgumentException("folds must be at least 2, got " + folds);
        }
        if (gridFolds < 2) {
            throw new IllegalArgumentException("gridFolds must be at least 2, got " + gridFolds);
        }
        if (maxInstances < 2) {
            throw new IllegalArgumentException("maxInstances must be at least 2, got " + maxInstances);
        }
        if (gridMaxInstances < 2) {
            throw new IllegalArgumentException("gridMaxInstances must be at least 2, got " + gridMaxInstances);
        }
        if (threads < 1) {
            throw new IllegalArgumentException("threads must be at least 1, got " + threads);
        }
        if (balance == null) {
            throw new IllegalArgumentException("balance must be none, weight, cost or error");
        }
        if (!(cutoff > 0 && cutoff < 1)) {
            throw new IllegalArgumentException("cutoff must be in (0, 1), got " + cutoff);
        }
        for (double c : cutoffs) {
            if (!(c > 0 && c < 1)) {
                throw new IllegalArgumentException("cutoffs must be in (0, 1), got " + c);
            }
        }
        if (!(f1Tolerance >= 0 && f1Tolerance < 1)) {
            throw new IllegalArgumentException("f1Tolerance must be in [0, 1), got " + f1Tolerance);
        }
        if (gridConfidence.length == 0 || gridMinLeaf.length == 0) {
            throw new IllegalArgumentException("the J48 selection grid must not be empty");
        }
        for (double c : gridConfidence) {
            if (!(c > 0 && c <= 0.5)) {
                throw new IllegalArgumentException("gridConfidence values must be in (0, 0.5], got " + c);
            }
        }
        for (int m : gridMinLeaf) {
            if (m < 1) {
                throw new IllegalArgumentException("gridMinLeaf values must be at least 1, got " + m);
            }
        }
        return this;
    }

    @Override
    public String toString() {
        return "TrainerOptions(classifier=" + classifier + ", selectJ48=" + selectJ48 + ", folds=" + folds
            + ", seed=" + seed + ", maxInstances=" + maxInstances + ", balance=" + balance.id()
            + ", cutoff=" + cutoff + ", cutoffs=" + Arrays.toString(cutoffs) + ", f1Tolerance=" + f1Tolerance
            + ", gridConfidence=" + Arrays.toString(gridConfidence) + ", gridMinLeaf=" + Arrays.toString(gridMinLeaf)
            + ", gridMaxInstances=" + gridMaxInstances + ", gridFolds=" + gridFolds + ", threads=" + threads
            + ", crossValidate=" + crossValidate + ")";
    }
}
