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
import org.lass.scene.RenderSummary;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code lass demo}: the user's question answered on the gumbo-and-teapot scene at a modest
 * resolution: is a learned render, training included, cheaper than Sunflow's own adaptive render
 * at the same quality? A full-depth render (the reference), a {@code --learn} render (a share of
 * buckets at full depth, training, the rest learned) and Sunflow's contrast 0.1 render, each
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

    @Option(names = "-v", paramLabel = "LEVEL", defaultValue = "0",
            description = "Sunflow log verbosity 0..4. Default: ${DEFAULT-VALUE}.")
    int verbosity;

    @Option(names = "-threads", paramLabel = "N", defaultValue = "0",
            description = "Render threads, 0 for one per core. Default: ${DEFAULT-VALUE}.")
    int threads;

    @Option(names = "-resolution", arity = "2", paramLabel = "N",
            description = "Image width and height. Default: 400 225.")
    int[] resolution = {400, 225};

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
        String scene = home.resolve(SCENE).toString();
        Path reference = out.resolve("reference.png");
        Path model = out.resolve("gumbo_teapot-learned.model");
        Files.deleteIfExists(model); // an earlier run's model is not this run's
        String[] common = {"-resolution", Integer.toString(resolution[0]), Integer.toString(resolution[1]),
            "-aa", "0", "2", "-threads", Integer.toString(threads), "-v", Integer.toString(verbosity)};
        List<Line> lines = new ArrayList<>();

        io.err().println("[demo] 1/5 full-depth render (the reference the others are measured against) ...");
        lines.add(line("full depth (aa 2 2, reference)", render(concat(new String[] {scene, "--policy", "full", "-o",
            reference.toString()}, common))));

        io.err().println("[demo] 2/5 lass --learn: full-depth patches, the probe, training and the match, the buckets ...");
        RenderCommand.Result learned = render(concat(new String[] {scene, "--learn", "--save-model", model.toString(),
            "--reference", reference.toString(), "--heatmap", out.resolve("learned-heatmap.png").toString(),
            "-o", out.resolve("learned.png").toString()}, common));
        Line learnedLine = line("lass --learn (training included)", learned);
        lines.add(learnedLine);

        io.err().println("[demo] 3/5 Sunflow's own adaptive sampler (contrast 0.1) ...");
        Line stockLine = line("Sunflow bucket, contrast 0.1", render(concat(new String[] {scene, "-sampler", "bucket",
            "-contrast", "0.1", "--reference", reference.toString(), "-o", out.resolve("sunflow-contrast.png").toString()},
            common)));
        lines.add(stockLine);

        io.err().println("[demo] 4/5 Sunflow's rule through lass's sampler, for its heatmap ...");
        RenderCommand.Result heat = render(concat(new String[] {scene, "--policy", "contrast", "--heatmap",
            out.resolve("sunflow-contrast-heatmap.png").toString()}, common));
        io.err().println(String.format(Locale.ROOT, "[demo] contrast policy samples/pixel %.3f",
            heat.render().lass().gridSamplesPerPixel()));

        // The model --learn trained, or the shipped general model when the probe found learning would not pay.
        Path reusedModel = Files.isRegularFile(model) ? model : home.resolve(GENERAL_MODEL);
        io.err().println("[demo] 5/5 " + (reusedModel == model ? "that model" : "the shipped general model")
            + " on two other cameras (no training, its cutoff matched there), against Sunflow's rule ...");
        List<Line[]> reuse = new ArrayList<>();
        for (String view : VIEWS) {
            String viewScene = home.resolve("scenes/gumbo_view_" + view + ".sc").toString();
            Path viewReference = out.resolve("view-" + view + "-reference.png");
            render(concat(new String[] {viewScene, "--policy", "full", "-o", viewReference.toString()}, common));
            Line reused = line(view + " view: lass --adaptive --match", render(concat(new String[] {viewScene,
                "--adaptive", reusedModel.toString(), "--match", "--reference", viewReference.toString(), "-o",
                out.resolve("view-" + view + "-learned.png").toString()}, common)));
            Line stock = line(view + " view: Sunflow contrast 0.1", render(concat(new String[] {viewScene, "-sampler",
                "bucket", "-contrast", "0.1", "--reference", viewReference.toString(), "-o",
                out.resolve("view-" + view + "-sunflow-contrast.png").toString()}, common)));
            reuse.add(new Line[] {reused, stock});
        }

        StringBuilder table = new StringBuilder();
        table.append(String.format(Locale.ROOT, "lass demo: %s at %dx%d, aa 0 2, %s%n%n", SCENE, resolution[0],
            resolution[1], "PSNR against the full-depth render"));
        table.append(String.format(Locale.ROOT, "%-38s %9s %12s %9s %14s%n", "method", "time s", "samples/px", "PSNR dB",
            "visible px"));
        for (Line l : lines) {
            table.append(String.format(Locale.ROOT, "%-38s %9.2f %12.3f %9s %14s%n", l.method(), l.seconds(), l.samples(),
                l.psnr(), l.visible()));
        }
        table.append(String.format(Locale.ROOT, "%n--learn against Sunflow's contrast 0.1: %.3fx the samples, %.3fx the time"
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

    private RenderCommand.Result render(String[] args) {
        RenderCommand render = new RenderCommand(io);
        new CommandLine(render).parseArgs(args);
        return render.execute();
    }

    private static String[] concat(String[] a, String[] b) {
        String[] r = new String[a.length + b.length];
        System.arraycopy(a, 0, r, 0, a.length);
        System.arraycopy(b, 0, r, a.length, b.length);
        return r;
    }

    /** A table line from the render's own figures; PSNR and visible errors when it had a reference. */
    private static Line line(String method, RenderCommand.Result result) {
        ErrorReport error = result.error();
        return new Line(method, result.render().wallTimeSeconds(), result.render().samples().primarySamplesPerPixel(),
            error == null ? "(ref)" : error.psnrText(), error == null ? "" : Long.toString(error.visibleErrorPixels()));
    }
}
