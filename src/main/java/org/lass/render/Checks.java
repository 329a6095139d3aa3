package org.lass.render;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

import org.lass.model.ModelTarget;
import org.lass.training.Balance;
import org.lass.training.ClassifierSpec;
import org.lass.training.TrainerOptions;

/**
 * The checks a job's values share with {@code lass train} and the preview: trainer settings, the
 * threshold and cutoff, and the files a command writes, each a {@link UsageException} with the
 * command line's message.
 */
public final class Checks {
    private Checks() {
    }

    /**
     * Trainer settings from command-line values, checked (classifier name and options included);
     * shared by {@code render --train} and {@code train}. Bad values are usage errors.
     */
    public static TrainerOptions trainerOptions(String classifier, int folds, long seed, int maxInstances, Balance balance,
                                         boolean selectJ48, double cutoff) {
        return trainerOptions(classifier, folds, seed, maxInstances, balance, selectJ48, cutoff, ModelTarget.CLASS);
    }

    /** As above, for training data with the given target (the classifier and the balance must suit it). */
    public static TrainerOptions trainerOptions(String classifier, int folds, long seed, int maxInstances, Balance balance,
                                         boolean selectJ48, double cutoff, ModelTarget target) {
        TrainerOptions opts = new TrainerOptions();
        opts.classifier = classifier;
        opts.folds = folds;
        opts.seed = seed;
        opts.maxInstances = maxInstances;
        opts.balance = balance;
        opts.selectJ48 = selectJ48;
        opts.cutoff = cutoff;
        parse(opts::validate);
        parse(() -> ClassifierSpec.parse(classifier, target));
        if (opts.balance == Balance.ERROR && target != ModelTarget.SCORE) {
            throw new UsageException("--balance error weighs nodes by their label score: it needs the score target"
                + " (--target score when rendering, or a score ARFF)");
        }
        if (opts.balance == Balance.COST && target == ModelTarget.SCORE) {
            throw new UsageException("--balance cost needs the class target; for score models use none, weight or error");
        }
        return opts;
    }

    /** What is wrong with a {@code --threshold} value, or null: the one wording of the check. */
    public static String thresholdProblem(double threshold) {
        return !(threshold >= 0) || Double.isInfinite(threshold)
            ? "--threshold must be a finite number >= 0, got " + threshold : null;
    }

    /** Refuses a cutoff above 1 for a model of P(refine). */
    static void requireProbabilityCutoff(double cutoff) {
        if (cutoff > 1) {
            throw new UsageException("--cutoff must be in [0, 1] for a model of P(refine), got " + cutoff);
        }
    }

    interface Check<T> {
        T get();
    }

    static <T> T parse(Check<T> check) {
        try {
            return check.get();
        } catch (IllegalArgumentException e) {
            throw new UsageException(e.getMessage());
        }
    }

    static void requirePngTarget(Path file, String flag) {
        if (!file.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".png")) {
            throw new UsageException(flag + " writes a PNG: give a .png file name, got " + file);
        }
        requireWritableTarget(file, flag);
    }

    public static void requireWritableTarget(Path file, String flag) {
        Path parent = file.toAbsolutePath().getParent();
        if (parent == null || !Files.isDirectory(parent)) {
            throw new UsageException(flag + ": folder does not exist: " + parent);
        }
        if (!Files.isWritable(parent)) {
            throw new UsageException(flag + ": folder is not writable: " + parent);
        }
        if (Files.isDirectory(file)) {
            throw new UsageException(flag + ": " + file + " is a folder");
        }
    }

}
