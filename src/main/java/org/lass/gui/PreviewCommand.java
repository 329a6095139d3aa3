package org.lass.gui;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;

import org.lass.flags.CutoffFlag;
import org.lass.flags.ImageFlags;
import org.lass.flags.LabelFlags;
import org.lass.flags.PolicyFlags;
import org.lass.flags.PolicyName;
import org.lass.flags.QualityFlag;
import org.lass.flags.ReferenceFlag;
import org.lass.image.ImageBuffer;
import org.lass.image.ImageIo;
import org.lass.model.ModelFile;
import org.lass.model.ModelTarget;
import org.lass.render.Backend;
import org.lass.render.Checks;
import org.lass.render.ImageSettings;
import org.lass.render.LabelSettings;
import org.lass.render.TrainingSettings;
import org.lass.render.UsageException;
import org.lass.scene.SunflowLog;

import picocli.CommandLine;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Parameters;

/**
 * {@code lass preview [SCENE] [flags]}: opens the preview window and renders the scene in it.
 * Every flag is checked, and the model and reference are read, before the window opens, so bad
 * input is a one-line error. The command returns when the window is closed. Its flags are
 * render's (the mixins of {@code org.lass.flags}), checked by render's rules with render's
 * messages; it takes a subset of them, and {@code --policy} also takes the preview's two names
 * ({@link PolicyName#IPR}, {@link PolicyName#LEARN}).
 *
 * <p>This class touches no AWT or Swing class until {@link #call()} runs, so registering it in
 * the command line costs nothing when the preview is not used.
 */
@Command(name = "preview", mixinStandardHelpOptions = true, separator = " ", sortOptions = false,
        description = "Open the preview window: a scene editor, the image as buckets finish (fit, zoom, pan), views"
                + " of primary samples per pixel, refine levels and the error against a reference, a comparison of two"
                + " policies, a pixel inspector and the log. Without SCENE the editor starts empty.")
public final class PreviewCommand implements Callable<Integer> {
    @Parameters(index = "0", arity = "0..1", paramLabel = "SCENE",
            description = "Scene file (.sc, .sca, .scb or .java) to render at once. Default: none, open one in the window.")
    Path scene;

    /** At most one of --policy, --train, --adaptive, --learn: render's group, with the preview's extra names. */
    @ArgGroup(exclusive = true, multiplicity = "0..1")
    PolicyFlags policy = new PolicyFlags();

    /** -aa, -resolution, -threads and -v, as render takes them. */
    @Mixin
    ImageFlags image = new ImageFlags();

    /** --reference, as render's. */
    @Mixin
    ReferenceFlag referenceFlag = new ReferenceFlag();

    /** --threshold and --label, as render's. */
    @Mixin
    LabelFlags labels = new LabelFlags();

    /** --cutoff, as render's. */
    @Mixin
    CutoffFlag cutoffFlag = new CutoffFlag();

    /** --quality, as render's: with --learn (or alone) the learning renders to it, with --adaptive the model's match. */
    @Mixin
    QualityFlag qualityFlag = new QualityFlag();

    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    private final PrintStream err;

    /** A command logging to standard error. */
    public PreviewCommand() {
        this(System.err);
    }

    /** A command writing Sunflow's log lines to {@code err}. */
    public PreviewCommand(PrintStream err) {
        this.err = err;
    }

    @Override
    public Integer call() throws Exception {
        PreparedPreview prepared = prepare();
        SunflowLog.install().verbosity(image.verbosity).stream(err);
        PreviewWindow window = PreviewWindow.open(prepared.request(), prepared.template(), prepared.reference(),
                reference() == null ? null : reference().toString());
        window.awaitClosed();
        return 0;
    }

    /** The checked inputs: the first render (null without a scene), the settings for later scenes, the reference. */
    record PreparedPreview(PreviewRequest request, PreviewRequest template, ImageBuffer reference) {
    }

    /**
     * Checks every flag and reads the model and the reference, without touching a window.
     *
     * @throws CommandLine.ParameterException for bad values (exit code 2)
     * @throws IOException when the model or the reference cannot be read
     */
    PreparedPreview prepare() throws IOException {
        PreviewRequest template;
        try {
            template = checkedRequest();
        } catch (UsageException | IllegalArgumentException e) {
            // Render's exceptions (a RenderOptionException is an IllegalArgumentException) with render's messages.
            throw usage(e.getMessage());
        }
        ImageBuffer referenceImage = reference() == null ? null : ImageIo.readBuffer(reference());
        PreviewRequest first = scene == null ? null : template;
        return new PreparedPreview(first, template, referenceImage);
    }

    /**
     * The request the flags ask for: the render job {@code lass render} builds from the same flags
     * (render's policy rules, {@link org.lass.render.PolicyChoice#withQuality} among them), every
     * value checked by render's rule for it; loads the model.
     */
    private PreviewRequest checkedRequest() throws IOException {
        ImageSettings settings = image.checked();
        if (scene != null && !Files.isRegularFile(scene)) {
            throw usage("scene file not found: " + scene);
        }
        PolicyFlags mode = policy == null ? new PolicyFlags() : policy;
        Double cutoff = cutoffFlag.cutoff;
        Double quality = qualityFlag.quality;
        qualityFlag.requireBeside(mode, cutoff);
        cutoffFlag.requireBeside(mode);
        // The values' own rules before any file is read, so a bad value is a usage error even beside a missing model.
        Checks.requireThreshold(labels.threshold);
        Checks.requireCutoff(cutoff);
        Checks.requireQuality(quality);
        PolicyName name = mode.policy;
        PreviewChoice choice;
        if (mode.adaptive != null) {
            ModelFile model = ModelFile.load(mode.adaptive);
            if (cutoff != null && model.target() == ModelTarget.CLASS) {
                // A model of P(refine): its cutoff's range, checked before the window opens (render checks it on loading).
                Checks.requireProbabilityCutoff(cutoff);
            }
            choice = PreviewChoice.learned(mode.adaptive, cutoff);
        } else if (mode.learn || name == PolicyName.LEARN || (quality != null && mode.train == null && name == null)) {
            choice = PreviewChoice.of(new org.lass.render.PolicyChoice.Learn(cutoff, null, Backend.AUTO), null);
        } else if (mode.train != null) {
            choice = PreviewChoice.training(mode.train);
        } else if (name == PolicyName.IPR) {
            choice = PreviewChoice.ipr();
        } else {
            choice = name == null ? PreviewChoice.defaults() : PreviewChoice.builtIn(name.builtIn());
        }
        if (quality != null) {
            choice = choice.withQuality(quality);
        }
        PreviewRequest request = new PreviewRequest(scene, choice, settings,
                new LabelSettings(labels.label, labels.threshold, null), TrainingSettings.DEFAULT, null);
        // render's checks of the job's values (the scene is checked above; the preview's renders read it later)
        request.job(scene == null ? Path.of("untitled.sc") : scene).checked();
        return request;
    }

    private Path reference() {
        return referenceFlag.reference;
    }

    private CommandLine.ParameterException usage(String message) {
        return new CommandLine.ParameterException(spec.commandLine(), message);
    }
}
