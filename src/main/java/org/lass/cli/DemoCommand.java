package org.lass.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.lass.io.AtomicFile;
import org.lass.metrics.ErrorReport;
import org.lass.render.Io;
import org.lass.scene.RenderSummary;
import org.lass.render.ImageSettings;
import org.lass.render.Outputs;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.render.Rendered;
import org.lass.sampling.Policies;
import org.lass.sampling.SunflowDefaults;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code lass demo}: the user's question answered on the gumbo-and-teapot scene at a modest
 * resolution: is a learned render, training included, cheaper than Sunflow's own adaptive render
 * at the same quality? A full-depth render (the reference), a {@code --learn} render (small
 * patches at full depth, training, the rest learned) and Sunflow's contrast 0.1 render, each
 * compared with the reference; a table of time, samples per pixel and PSNR, and the images, in
 * {@code out/demo/}. Paths are
 * relative to the lass folder (system property {@code lass.home}, set by the launcher).
 */
@Command(name = "demo", mixinStandardHelpOptions = true, separator = " ",
        description = "Render the demo scene with --learn (training included) and with Sunflow's contrast rule, "
                + "compare both with the full-depth reference; results in out/demo/.")
public final class DemoCommand implements Callable<Integer> {
    /** The demo scene, relative to the lass folder. */
    static final String SCENE = "scenes/gumbo_teapot.sc";
    /** Other cameras of the demo scene's set, rendered with the model the demo learned. */
    static final String[] VIEWS = {"side", "high"};
    static final String GENERAL_MODEL = "models/general-context-reptree-t0.05.model";
    /**
     * The demo's image: its size (a flag), its anti-aliasing depths, and the contrast of Sunflow's
     * own render (Sunflow's default).
     */
    static final int WIDTH = 400;
    static final int HEIGHT = 225;
    static final int AA_MIN = 0;
    static final int AA_MAX = 2;
    static final float CONTRAST = SunflowDefaults.CONTRAST;
    /** The demo's log: quiet, its own lines tell the steps. */
    static final int VERBOSITY = 0;

    @Option(names = "-v", paramLabel = "LEVEL", defaultValue = "" + VERBOSITY,
            description = "Sunflow log verbosity 0.." + ImageSettings.MAX_VERBOSITY + ". Default: ${DEFAULT-VALUE}.")
    int verbosity;

    @Option(names = "-threads", paramLabel = "N", defaultValue = "" + SunflowDefaults.THREADS,
            description = "Render threads, 0 for one per core. Default: ${DEFAULT-VALUE}.")
    int threads;

    @Option(names = "-resolution", arity = "2", paramLabel = "N",
            description = "Image width and height. Default: " + WIDTH + " " + HEIGHT + ".")
    int[] resolution = {WIDTH, HEIGHT};

    private final Io io;

    public DemoCommand(Io io) {
        this.io = io;
    }

    static Path home() {
        return Path.of(System.getProperty("lass.home", ".")).toAbsolutePath().normalize();
    }

    /** One line of the demo's table. */
    record Line(String method, double seconds, double samples, String psnr, String visible) {
    }

    @Override
    public Integer call() throws IOException {
        Path home = home();
        Path out = home.resolve("out/demo");
        Files.createDirectories(out);
        Path scene = home.resolve(SCENE);
        Path reference = out.resolve("reference.png");
        Path model = out.resolve("gumbo_teapot-learned.model");
        Files.deleteIfExists(model); // an earlier run's model is not this run's
        ImageSettings image = ImageSettings.SCENE.withResolution(resolution[0], resolution[1]).withAntiAliasing(AA_MIN, AA_MAX)
            .withThreads(threads).withVerbosity(verbosity);
        // Sunflow's own adaptive sampler at its default contrast, through its bucket sampler.
        ImageSettings stock = image.withSampler(SunflowDefaults.SAMPLER).withContrast(CONTRAST);
        String contrast = "contrast " + CONTRAST;
        PolicyChoice full = new PolicyChoice.BuiltIn(Policies.FULL);
        List<Line> lines = new ArrayList<>();

        io.err().println("[demo] 1/5 full-depth render (the reference the others are measured against) ...");
        lines.add(line("full depth (aa " + AA_MAX + " " + AA_MAX + ", reference)", render(job(scene, image, full, new Outputs(reference, null, null,
            null, null)))));

        io.err().println("[demo] 2/5 lass --learn: full-depth patches, the probe, training and the match, the buckets ...");
        Rendered learned = render(job(scene, image, new PolicyChoice.Learn(null, null, null), new Outputs(
            out.resolve("learned.png"), out.resolve("learned-heatmap.png"), reference, model, null)));
        Line learnedLine = line("lass --learn (training included)", learned);
        lines.add(learnedLine);

        io.err().println("[demo] 3/5 Sunflow's own adaptive sampler (" + contrast + ") ...");
        Line stockLine = line("Sunflow bucket, " + contrast, render(job(scene, stock, new PolicyChoice.Stock(),
            new Outputs(out.resolve("sunflow-contrast.png"), null, reference, null, null))));
        lines.add(stockLine);

        io.err().println("[demo] 4/5 Sunflow's rule through lass's sampler, for its heatmap ...");
        Rendered heat = render(job(scene, image, new PolicyChoice.BuiltIn(Policies.CONTRAST),
            Outputs.NONE.withHeatmap(out.resolve("sunflow-contrast-heatmap.png"))));
        io.err().println(String.format(Locale.ROOT, "[demo] contrast policy samples/pixel %.3f",
            heat.render().lass().gridSamplesPerPixel()));

        // The model --learn trained, or the shipped general model when the probe found learning would not pay.
        Path reusedModel = Files.isRegularFile(model) ? model : home.resolve(GENERAL_MODEL);
        io.err().println("[demo] 5/5 " + (reusedModel == model ? "that model" : "the shipped general model")
            + " on two other cameras (no training, its cutoff matched there), against Sunflow's rule ...");
        List<Line[]> reuse = new ArrayList<>();
        for (String view : VIEWS) {
            Path viewScene = home.resolve("scenes/gumbo_view_" + view + ".sc");
            Path viewReference = out.resolve("view-" + view + "-reference.png");
            render(job(viewScene, image, full, Outputs.NONE.withImage(viewReference)));
            Line reused = line(view + " view: lass --adaptive --match", render(job(viewScene, image,
                new PolicyChoice.Match(reusedModel, null, null), new Outputs(out.resolve("view-" + view + "-learned.png"),
                null, viewReference, null, null))));
            Line stockView = line(view + " view: Sunflow " + contrast, render(job(viewScene, stock,
                new PolicyChoice.Stock(), new Outputs(out.resolve("view-" + view + "-sunflow-contrast.png"), null,
                viewReference, null, null))));
            reuse.add(new Line[] {reused, stockView});
        }

        StringBuilder table = new StringBuilder();
        table.append(String.format(Locale.ROOT, "lass demo: %s at %dx%d, aa %d %d, %s%n%n", SCENE, resolution[0],
            resolution[1], AA_MIN, AA_MAX, "PSNR against the full-depth render"));
        table.append(String.format(Locale.ROOT, "%-38s %9s %12s %9s %14s%n", "method", "time s", "samples/px", "PSNR dB",
            "visible px"));
        for (Line l : lines) {
            table.append(String.format(Locale.ROOT, "%-38s %9.2f %12.3f %9s %14s%n", l.method(), l.seconds(), l.samples(),
                l.psnr(), l.visible()));
        }
        table.append(String.format(Locale.ROOT, "%n--learn against Sunflow's " + contrast + ": %.3fx the samples, %.3fx the time"
            + " (its probe, patches, training and match included), PSNR %s against %s dB.%n", learnedLine.samples()
            / stockLine.samples(), learnedLine.seconds() / stockLine.seconds(), learnedLine.psnr(), stockLine.psnr()));
        // The policy line and the learning's phases as the render's summary words them (one formatter).
        RenderSummary split = learned.summary();
        table.append("--learn's policy: ").append(split.value("policy")).append('\n');
        for (String part : new String[] {"learning budget", "full-depth patches", "training", "quality match",
            "learning cost", "buckets"}) {
            if (split.value(part) != null) {
                table.append("  ").append(part).append(": ").append(split.value(part)).append('\n');
            }
        }
        table.append(String.format(Locale.ROOT, "%n" + (reusedModel == model ? "The model --learn trained"
            : "The shipped general model") + ", its cutoff matched, on other cameras of the same set"
            + " (scenes/gumbo_view_*.sc):"
            + "%n%n%-38s %9s %12s %9s %14s%n", "method", "time s", "samples/px", "PSNR dB", "visible px"));
        for (Line[] pair : reuse) {
            for (Line l : pair) {
                table.append(String.format(Locale.ROOT, "%-38s %9.2f %12.3f %9s %14s%n", l.method(), l.seconds(),
                    l.samples(), l.psnr(), l.visible()));
            }
            table.append(String.format(Locale.ROOT, "%-38s %9.3fx %11.3fx%n", "  reused model / Sunflow",
                pair[0].seconds() / pair[1].seconds(), pair[0].samples() / pair[1].samples()));
        }
        table.append(String.format(Locale.ROOT, "%nTimes are single renders on this machine (see ./lass bench for medians"
            + " and curves). %s%n", Files.isRegularFile(model) ? "The model --learn trained is in " + model
            + " (use it with --adaptive)." : "--learn trained no model: the probe found learning would not pay at this"
            + " size (try -resolution 800 450)."));
        table.append("Images: ").append(out).append(" (reference.png, learned.png, sunflow-contrast.png, *-heatmap.png,"
            + " view-*.png)\n");
        AtomicFile.writeString(out.resolve("summary.txt"), table.toString(), "demo summary");
        io.out().print(table);
        return 0;
    }

    private static RenderJob job(Path scene, ImageSettings image, PolicyChoice policy, Outputs outputs) {
        return RenderJob.of(scene).withImage(image).withPolicy(policy).withOutputs(outputs);
    }

    private Rendered render(RenderJob job) {
        return job.renderOne(io);
    }

    /** A table line from the render's own figures; PSNR and visible errors when it had a reference. */
    private static Line line(String method, Rendered result) {
        ErrorReport error = result.error();
        return new Line(method, result.render().wallTimeSeconds(), result.render().samples().primarySamplesPerPixel(),
            error == null ? "(ref)" : error.psnrText(), error == null ? "" : Long.toString(error.visibleErrorPixels()));
    }
}
