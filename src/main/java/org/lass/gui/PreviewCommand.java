package org.lass.gui;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;

import org.lass.features.LabelKind;
import org.lass.flags.CutoffFlag;
import org.lass.flags.ImageFlags;
import org.lass.flags.LabelFlags;
import org.lass.flags.PolicyFlags;
import org.lass.flags.PolicyName;
import org.lass.flags.ReferenceFlag;
import org.lass.metrics.ImageBuffer;
import org.lass.metrics.ImageIo;
import org.lass.model.ModelFile;
import org.lass.render.Checks;
import org.lass.render.ImageSettings;
import org.lass.render.UsageException;
import org.lass.scene.SunflowLog;
import org.lass.training.RenderDefaults;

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

    /** The request the flags ask for, every value checked by render's rule for it; loads the model. */
    private PreviewRequest checkedRequest() throws IOException {
        ImageSettings settings = image.checked();
        Double threshold = labels.threshold;
        Checks.requireThreshold(threshold);
        Double cutoff = cutoffFlag.cutoff;
        if (cutoff != null) {
            // The preview's learned policy reads the model's P(refine); a score model's cutoff is render's only.
            Checks.requireProbabilityCutoff(cutoff);
        }
        if (scene != null && !Files.isRegularFile(scene)) {
            throw usage("scene file not found: " + scene);
        }
        double t = threshold == null ? RenderDefaults.THRESHOLD : threshold;
        LabelKind label = labels.labelOrDefault();
        PolicyName name = policy == null ? null : policy.policy;
        PolicyChoice choice;
        if (policy != null && policy.adaptive != null) {
            ModelFile model = ModelFile.load(policy.adaptive);
            choice = PolicyChoice.learned(model, cutoffFlag.orElse(RenderDefaults.CUTOFF));
        } else if (policy != null && (policy.learn || name == PolicyName.LEARN)) {
            choice = PolicyChoice.learn();
        } else if (policy != null && policy.train != null) {
            choice = PolicyChoice.training(policy.train, t);
        } else if (name == PolicyName.IPR) {
            choice = PolicyChoice.ipr();
        } else {
            choice = PolicyChoice.named(name == null ? "contrast" : name.builtIn().id(), t, label);
        }
        return new PreviewRequest(scene, choice, image.size(), image.depths(), settings.threads());
    }

    private Path reference() {
        return referenceFlag.reference;
    }

    private CommandLine.ParameterException usage(String message) {
        return new CommandLine.ParameterException(spec.commandLine(), message);
    }
}
