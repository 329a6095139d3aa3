package org.lass.cli;

import org.lass.training.ArffSample;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.lass.flags.CutoffFlag;
import org.lass.flags.TrainingFlags;
import org.lass.model.ModelFile;
import org.lass.model.ModelTarget;
import org.lass.render.Checks;
import org.lass.render.Io;
import org.lass.render.UsageException;
import org.lass.training.ArffSet;
import org.lass.training.RenderDefaults;
import org.lass.training.Trainer;
import org.lass.training.TrainerOptions;
import org.lass.training.TrainingResult;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code lass train ARFF... -o MODEL}: trains from one lass ARFF (for example one edited in the Weka
 * Explorer) or from several, one model of several scenes (each scene an even share of the instances
 * and an equal share of the weight, see {@link ArffSet}); a plain fit unless {@code --report} asks
 * for cross-validated figures. {@code lass train --import FILE.model --arff ARFF -o MODEL} wraps a model the Weka GUI
 * saved from a lass ARFF into a lass model file. The training flags are render {@code --train}'s
 * ({@link TrainingFlags}, {@link CutoffFlag}): same names, texts, defaults and rules.
 */
@Command(name = "train", mixinStandardHelpOptions = true, separator = " ", sortOptions = false,
    description = "Train a refine classifier from lass ARFFs (several: one model of all their scenes), or import a model"
        + " saved by the Weka Explorer.")
public final class TrainCommand implements Callable<Integer> {
    @Parameters(arity = "0..*", paramLabel = "ARFF", description = "Training instances written by lass (.arff or .arff.gz); "
        + "several train one model of all their scenes.")
    List<Path> arffs;

    @Option(names = {"-o", "--output"}, paramLabel = "MODEL", required = true, description = "Model file to write (its report goes to MODEL.json).")
    Path output;

    /** --classifier, --arff, --folds, --seed, --balance, --max-instances, --select: render --train's own flags. */
    @Mixin
    TrainingFlags training = new TrainingFlags();

    @Option(names = "--report", description = "Cross-validate the model and put the figures in the report (and MODEL.json);"
        + " without it training is a plain fit.")
    boolean report;

    /** --cutoff, as render's: with --report, the headline figures' cutoff. */
    @Mixin
    CutoffFlag cutoffFlag = new CutoffFlag();

    @Option(names = "--import", paramLabel = "FILE.model", description = "A model saved by the Weka Explorer; needs --arff.")
    Path importModel;

    private final Io io;

    public TrainCommand(Io io) {
        this.io = io;
    }

    @Override
    public Integer call() throws Exception {
        // The flags' values first, by render's rules, so a bad value reads the same from both commands.
        double cutoff = cutoffFlag.orElse(RenderDefaults.CUTOFF);
        Checks.requireTrainingCutoff(cutoff);
        int maxInstances = training.maxInstancesOr(RenderDefaults.TRAIN_MAX_INSTANCES);
        Checks.requireWritableTarget(output, "-o");
        Path importArff = training.arff;
        if (importModel != null) {
            if (arffs != null && !arffs.isEmpty()) {
                throw new UsageException("--import takes its ARFF through --arff, not as a parameter");
            }
            if (importArff == null) {
                throw new UsageException("--import needs --arff ARFF (the lass ARFF the model was trained on)");
            }
            ModelFile model = ModelFile.importWekaModel(importModel, importArff);
            model.save(output);
            io.out().println("imported " + importModel + " as " + output + ": " + model.info());
            return 0;
        }
        if (arffs == null || arffs.isEmpty()) {
            throw new UsageException("train needs an ARFF file (or --import FILE.model --arff ARFF)");
        }
        if (importArff != null) {
            throw new UsageException("--arff names the ARFF of a Weka model (--import FILE.model); give training ARFFs as"
                + " parameters");
        }
        for (Path arff : arffs) {
            if (!Files.isRegularFile(arff)) {
                throw new UsageException("ARFF file not found: " + arff);
            }
        }
        if (arffs.size() > 1) {
            // Several scenes train one model only when their data mean the same thing.
            String mismatch = ArffSet.firstMismatch(arffs);
            if (mismatch != null) {
                throw new UsageException(mismatch);
            }
            if (maxInstances / arffs.size() < 2) {
                throw new UsageException("--max-instances " + maxInstances + " leaves fewer than 2 instances for each of the "
                    + arffs.size() + " ARFFs");
            }
        }
        // The ARFF's header says what the model predicts (class or score); options are checked against it.
        ModelTarget target = ArffSample.targetOf(arffs.get(0));
        TrainerOptions opts = Checks.trainerOptions(training.classifierOr(RenderDefaults.TRAIN_CLASSIFIER), training.folds,
            training.seed, maxInstances, training.balance, training.selecting(), cutoff, target);
        opts.crossValidate = report;
        TrainingResult result = Trainer.trainFromArffs(arffs, output, opts, null);
        io.out().print(result.report().toText());
        io.out().println("wrote " + output + " and " + result.report().reportPath());
        return 0;
    }
}
