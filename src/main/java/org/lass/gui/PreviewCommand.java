package org.lass.gui;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;

import org.lass.features.LabelKind;
import org.lass.metrics.ImageBuffer;
import org.lass.metrics.ImageIo;
import org.lass.model.ModelFile;
import org.lass.scene.SunflowLog;

import picocli.CommandLine;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code lass preview [SCENE] [flags]}: opens the preview window and renders the scene in it.
 * Every flag is checked, and the model and reference are read, before the window opens, so bad
 * input is a one-line error. The command returns when the window is closed.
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

    @ArgGroup(exclusive = true, multiplicity = "0..1")
    PolicyFlags policy = new PolicyFlags();

    /** The three ways to pick the refine policy; at most one. */
    static final class PolicyFlags {
        @Option(names = "--adaptive", paramLabel = "MODEL",
                description = "Render with the learned policy of this model file.")
        Path adaptive;

        @Option(names = "--train", paramLabel = "MODEL",
                description = "Show the training pass (the full policy); training itself runs from the command line:"
                        + " ./lass render SCENE --train MODEL.")
        Path train;

        @Option(names = "--policy", paramLabel = "NAME",
                description = "Built-in policy: full, contrast or oracle; or ipr (Sunflow's progressive sampler)."
                        + " Default: contrast.")
        String name;

        @Option(names = "--learn", description = "Show render --learn's two phases: a share of the buckets at full"
                + " depth, training, then the other buckets with the learned model (render --learn's defaults and"
                + " bytes).")
        boolean learn;
    }

    @Option(names = "-aa", arity = "2", paramLabel = "MIN MAX", hideParamSyntax = true,
            description = "Anti-aliasing depths: MIN coarsest, MAX finest (-4..5). Default: the scene's value.")
    int[] antiAliasing;

    @Option(names = "-resolution", arity = "2", paramLabel = "W H", hideParamSyntax = true,
            description = "Image width and height in pixels. Default: the scene's value.")
    int[] resolution;

    @Option(names = "-threads", paramLabel = "N",
            description = "Render threads, 0 for one per core. Default: the scene's value.")
    Integer threads;

    @Option(names = "--reference", paramLabel = "FILE",
            description = "Reference image (PNG) of the same size: enables the error view and PSNR. Default: none.")
    Path reference;

    @Option(names = "--label", paramLabel = "KIND", defaultValue = "mean",
            description = "Label of the oracle policy: mean or mse. Default: ${DEFAULT-VALUE}.")
    String label;

    @Option(names = "--threshold", paramLabel = "T", defaultValue = "" + org.lass.training.RenderDefaults.THRESHOLD,
            description = "Label threshold of the oracle policy (summed |RGB| difference). Default: ${DEFAULT-VALUE}.")
    double threshold;

    @Option(names = "--cutoff", paramLabel = "P", defaultValue = "" + org.lass.training.RenderDefaults.CUTOFF,
            description = "Probability of refine at or above which the learned policy refines. Default: ${DEFAULT-VALUE}.")
    double cutoff;

    @Option(names = "-v", paramLabel = "LEVEL", defaultValue = "2",
            description = "Sunflow log verbosity: 0 none, 1 errors, 2 warnings, 3 info, 4 details. Default: ${DEFAULT-VALUE}.")
    int verbosity;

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
        SunflowLog.install().verbosity(verbosity).stream(err);
        PreviewWindow window = PreviewWindow.open(prepared.request(), prepared.template(), prepared.reference(),
                reference == null ? null : reference.toString());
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
        if (verbosity < 0 || verbosity > 4) {
            throw usage("-v must be 0..4, got " + verbosity);
        }
        labelKind();
        if (PolicyChoice.thresholdProblem(threshold) != null) {
            throw usage(PolicyChoice.thresholdProblem(threshold));
        }
        if (PolicyChoice.cutoffProblem(cutoff) != null) {
            throw usage(PolicyChoice.cutoffProblem(cutoff));
        }
        if (resolution != null && (resolution[0] < 1 || resolution[1] < 1)) {
            throw usage("-resolution must be positive, got " + resolution[0] + " " + resolution[1]);
        }
        if (antiAliasing != null && antiAliasing[0] > antiAliasing[1]) {
            throw usage("-aa: MIN " + antiAliasing[0] + " is above MAX " + antiAliasing[1]);
        }
        if (threads != null && threads < 0) {
            throw usage("-threads must be >= 0, got " + threads);
        }
        if (scene != null && !Files.isRegularFile(scene)) {
            throw usage("scene file not found: " + scene);
        }
        PolicyChoice choice;
        try {
            if (policy != null && policy.adaptive != null) {
                ModelFile model = ModelFile.load(policy.adaptive);
                choice = PolicyChoice.learned(model, cutoff);
            } else if (policy != null && (policy.learn || PolicyChoice.LEARN.equals(policy.name))) {
                choice = PolicyChoice.learn();
            } else if (policy != null && policy.train != null) {
                choice = PolicyChoice.training(policy.train, threshold);
            } else {
                choice = PolicyChoice.named(policy != null && policy.name != null ? policy.name : "contrast", threshold,
                        labelKind());
            }
        } catch (IllegalArgumentException e) {
            throw usage(e.getMessage());
        }
        ImageBuffer referenceImage = reference == null ? null : ImageIo.readBuffer(reference);
        PreviewRequest template = new PreviewRequest(scene, choice, resolution,
                antiAliasing, threads);
        PreviewRequest first = scene == null ? null : template;
        return new PreparedPreview(first, template, referenceImage);
    }

    private LabelKind labelKind() {
        try {
            return LabelKind.parse(label);
        } catch (IllegalArgumentException e) {
            throw usage(e.getMessage());
        }
    }

    private CommandLine.ParameterException usage(String message) {
        return new CommandLine.ParameterException(spec.commandLine(), message);
    }
}
