package org.lass.render;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

import org.lass.model.ModelTarget;
import org.lass.training.Balance;
import org.lass.training.ClassifierSpec;
import org.lass.training.TrainerOptions;

/**
 * The checks a job's values share with {@code lass train}: trainer settings and the files a command
 * writes, each a {@link UsageException} with the command line's message.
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

    /** {@code --threshold}'s rule in every command: a finite number at least 0. */
    public static void requireThreshold(Double threshold) {
        if (threshold != null && (!(threshold >= 0) || Double.isInfinite(threshold))) {
            throw new UsageException("--threshold must be a finite number >= 0, got " + threshold);
        }
    }

    /** {@code --quality}'s rule in every command (render, the preview's flag and its field): a PSNR in (0, 100] dB. */
    public static void requireQuality(Double quality) {
        if (quality != null && !(quality > 0 && quality <= 100)) {
            throw new UsageException("--quality must be a PSNR in (0, 100] dB, got " + quality);
        }
    }

    /** {@code --cutoff}'s rule in every command: a finite number at least 0 (a score model's may exceed 1). */
    public static void requireCutoff(Double cutoff) {
        if (cutoff != null && !(cutoff >= 0 && cutoff < Double.POSITIVE_INFINITY)) {
            throw new UsageException("--cutoff must be a finite number >= 0, got " + cutoff);
        }
    }

    /** {@code --cutoff} of a model of P(refine): also at most 1. */
    public static void requireProbabilityCutoff(double cutoff) {
        requireCutoff(cutoff);
        if (cutoff > 1) {
            throw new UsageException("--cutoff must be in [0, 1] for a model of P(refine), got " + cutoff);
        }
    }

    /** {@code --cutoff} of a training report's headline figures ({@code render --train}, {@code lass train}): in (0, 1). */
    public static void requireTrainingCutoff(double cutoff) {
        requireCutoff(cutoff);
        if (!(cutoff > 0 && cutoff < 1)) {
            throw new UsageException("--cutoff must be in (0, 1) for a training report (--train, lass train), got "
                + cutoff);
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


    /**
     * {@code --store DIR}: only beside a render that learns ({@code --learn} or {@code --quality}
     * without a model), and DIR a folder or not there yet (the first write makes it).
     */
    static void requireStore(Path store, boolean train, boolean adaptive, boolean learn) {
        if (train) {
            throw new UsageException("--store keeps the models --learn and --quality learn: not with --train (which"
                + " writes its model itself)");
        }
        if (adaptive) {
            throw new UsageException("--store keeps the models --learn and --quality learn: not with --adaptive (render"
                + " with a stored entry as --adaptive DIR/KEY.model --match)");
        }
        if (!learn) {
            throw new UsageException("--store needs --learn or --quality: it keeps the model they learn");
        }
        if (Files.exists(store) && !Files.isDirectory(store)) {
            throw new UsageException("--store " + store + " is not a folder");
        }
    }
}
