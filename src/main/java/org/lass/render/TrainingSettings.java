package org.lass.render;

import java.io.Serializable;

import org.lass.features.FeatureSet;
import org.lass.model.ModelTarget;
import org.lass.training.Balance;
import org.lass.training.RenderDefaults;

/**
 * How a render trains ({@link PolicyChoice.Train}, {@link PolicyChoice.Learn}); null keeps the
 * mode's default ({@code training.RenderDefaults}). The feature set also names what a given model
 * must read ({@link PolicyChoice.Learned}).
 *
 * <p>What a job asks for, with "the mode's default" left open (a {@code --train} render and a
 * {@code --learn} render default differently): {@code flags.TrainingFlags} fill it from the command
 * line, {@code render.JobValues} completes it into the trainer's own settings,
 * {@code training.TrainerOptions} (every value set, and the trainer's internal ones besides), with
 * {@link Checks#trainerOptions}.
 *
 * @param classifier the classifier as {@code training.ClassifierSpec} parses it, or null
 * @param folds cross-validation folds of {@code --train}'s report
 * @param seed seed of cross-validation and subsampling
 * @param balance class balance
 * @param maxInstances most instances loaded into Weka, or null
 * @param selectJ48 choose a plain J48's parameters by cross-validation
 * @param target what the model predicts, or null (class)
 * @param features the feature set, or null ({@code RenderDefaults.FEATURES} when training; a given model's own)
 */
public record TrainingSettings(String classifier, int folds, long seed, Balance balance, Integer maxInstances,
                               boolean selectJ48, ModelTarget target, FeatureSet features) implements Serializable {
    private static final long serialVersionUID = 1L;

    /** Every value its default. */
    public static final TrainingSettings DEFAULT = new TrainingSettings(null, RenderDefaults.FOLDS, RenderDefaults.SEED,
        RenderDefaults.BALANCE, null, false, null, null);

    public TrainingSettings {
        if (balance == null) {
            throw new IllegalArgumentException("a balance is needed (training.RenderDefaults.BALANCE by default)");
        }
    }
}
