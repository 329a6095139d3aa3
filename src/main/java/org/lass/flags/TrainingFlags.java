package org.lass.flags;

import java.nio.file.Path;

import org.lass.training.Balance;
import org.lass.training.ClassifierSpec;
import org.lass.training.RenderDefaults;
import org.lass.training.Trainer;
import org.lass.training.TrainerOptions;

import picocli.CommandLine.Option;

/**
 * How a classifier is trained: which one, its cross-validation, seed, class balance, instance limit
 * and J48 selection, and the ARFF beside it. A picocli mixin of {@code lass render} ({@code --train},
 * {@code --learn}) and {@code lass train}; values a mode sets differently ({@code --classifier},
 * {@code --max-instances}) are null when unset, the others carry {@link RenderDefaults}'s default.
 * Values are checked where they are used ({@link org.lass.render.Checks#trainerOptions}), with one
 * message for every command. The command line's face of a job's {@code render.TrainingSettings},
 * which {@code render.JobValues} completes into the trainer's {@code training.TrainerOptions}.
 */
public final class TrainingFlags {
    /** The fixed J48 options of {@code --train} and {@code lass train} without {@code --select}, as the help names them. */
    static final String FIXED_J48 = "-C " + Trainer.FIXED_CONFIDENCE + " -M " + Trainer.FIXED_MIN_LEAF;

    @Option(names = "--classifier", paramLabel = "SPEC",
        description = "With --train, --learn or lass train: j48, nb, reptree, rf, boost (class or score), m5p (score), or"
            + " 'weka.classifiers.CLASS OPTIONS'. Default: " + RenderDefaults.TRAIN_CLASSIFIER + " with --train and lass"
            + " train (fixed " + FIXED_J48 + " unless --select), " + RenderDefaults.LEARN_CLASSIFIER + " ("
            + ClassifierSpec.REPTREE_DEFAULTS + ") with --learn.")
    public String classifier;

    @Option(names = "--arff", paramLabel = "FILE",
        description = "With --train: keep the training instances in FILE (.arff or .arff.gz; default: a temporary"
            + " file). With a Weka Explorer model (render --adaptive FILE.model, lass train --import): the lass ARFF it"
            + " was trained on.")
    public Path arff;

    @Option(names = "--folds", paramLabel = "K", defaultValue = "" + RenderDefaults.FOLDS,
        description = "With --train or lass train --report: cross-validation folds. Default: ${DEFAULT-VALUE}.")
    public int folds = RenderDefaults.FOLDS;

    @Option(names = "--seed", paramLabel = "S", defaultValue = "" + RenderDefaults.SEED,
        description = "With --train, --learn or lass train: seed of cross-validation and subsampling."
            + " Default: ${DEFAULT-VALUE}.")
    public long seed = RenderDefaults.SEED;

    @Option(names = "--balance", paramLabel = "HOW", defaultValue = RenderDefaults.BALANCE_NAME,
        converter = Converters.BalanceName.class,
        description = "With --train, --learn or lass train: class balance, none, weight (instance weights), cost (Weka's"
            + " cost-sensitive wrapper; class target) or error (weights by the squared error a skipped node leaves;"
            + " score target). Default: ${DEFAULT-VALUE}.")
    public Balance balance = RenderDefaults.BALANCE;

    @Option(names = "--max-instances", paramLabel = "N",
        description = "With --train, --learn or lass train: most instances Weka loads (all positives, a weighted sample"
            + " of negatives; lass train splits them evenly over its ARFFs). Default: " + RenderDefaults.TRAIN_MAX_INSTANCES
            + " (--train, lass train), " + RenderDefaults.LEARN_MAX_INSTANCES + " (--learn).")
    public Integer maxInstances;

    @Option(names = "--select", description = "With --train or lass train and a plain j48: choose pruning confidence and"
        + " leaf size by cross-validation (the smallest tree within " + 100 * TrainerOptions.DEFAULT_F1_TOLERANCE
        + " F1 points of the best) instead of the fixed " + FIXED_J48 + "; the report has the cross-validated figures.")
    public boolean select;

    @Option(names = "--no-select", hidden = true, description = "The default (fixed J48 parameters); kept for scripts.")
    public boolean noSelect;

    /** The classifier asked for, else {@code modeDefault}. */
    public String classifierOr(String modeDefault) {
        return classifier == null ? modeDefault : classifier;
    }

    /** The instance limit asked for, else {@code modeDefault}. */
    public int maxInstancesOr(int modeDefault) {
        return maxInstances == null ? modeDefault : maxInstances;
    }

    /** Whether a plain J48's parameters are chosen by cross-validation ({@code --select}, not undone by {@code --no-select}). */
    public boolean selecting() {
        return select && !noSelect;
    }
}
