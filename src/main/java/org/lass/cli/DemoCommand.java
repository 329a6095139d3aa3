package org.lass.cli;

import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import org.lass.io.AtomicFile;
import org.lass.render.ImageSettings;
import org.lass.render.Io;
import org.lass.render.RenderJob;
import org.lass.sampling.SunflowDefaults;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code lass demo}: the main job paying, at equal quality. An animation (the turntable around the
 * gumbo-and-teapot set) rendered with {@code --learn}: the first frame pays for the model (its probe,
 * full-depth patches, training and match), later frames reuse it with no patches and no training. Each
 * frame is placed on Sunflow's rule's own front (a sweep of {@code -contrast}) at lass's PSNR, the
 * project's yardstick ({@link DemoRun}); the table prints time, samples per pixel and PSNR per method and
 * the ratios at equal PSNR ({@link DemoTable}). Images and {@code summary.txt} go to {@code out/demo/},
 * each written atomically. Paths are relative to the lass folder (system property {@code lass.home}, set
 * by the launcher).
 */
@Command(name = "demo", mixinStandardHelpOptions = true, separator = " ",
        description = "Render an 8-frame turntable with --learn (the first frame learns, later frames reuse its model)"
                + " and place every frame on Sunflow's rule's own -contrast front at equal PSNR against full depth;"
                + " a table of time, samples and PSNR; images in out/demo/.")
public final class DemoCommand implements Callable<Integer> {
    /** The demo's animation, relative to the lass folder: one eighth of a turn per frame. */
    static final String SCENE = "scenes/turntable.java";
    static final int FIRST_FRAME = 1;
    /** With {@code -views}: the set's cameras, the first learning the model the others reuse. */
    static final List<String> VIEWS = List.of("scenes/gumbo_teapot.sc", "scenes/gumbo_view_side.sc",
        "scenes/gumbo_view_high.sc");
    static final int LAST_FRAME = 8;
    /**
     * The demo's image: its size (a flag) and its anti-aliasing depths. The size is the largest measured
     * whose whole demo (references, replays, lass and the rule's timed renders) takes about a minute on 2
     * cores: about 100 CPU seconds, where 240x135 took about 140 (docs/results/demo.md). A larger image
     * gives the first frame's learning a smaller share; a single frame of this scene at 400x225 or less
     * falls back to the rule, which is why the demo is an animation.
     */
    static final int WIDTH = 200;
    static final int HEIGHT = 112;
    static final int AA_MIN = 0;
    static final int AA_MAX = 2;
    /**
     * The rule's sweep, Sunflow's -contrast thresholds from loose to tight around its default 0.1 (the
     * sweep of scripts/anim-equal-psnr.sh): wide enough that every frame's lass PSNR is bracketed.
     */
    static final List<Float> CONTRASTS = List.of(0.2f, 0.14f, SunflowDefaults.CONTRAST, 0.07f, 0.05f, 0.035f, 0.025f);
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

    @Option(names = "-views", description = "Render the set's three views (" + "gumbo_teapot, gumbo_view_side,"
            + " gumbo_view_high) with one model instead of the turntable: the first learns it into a store, the"
            + " others match the stored model.")
    boolean views;

    @Option(names = "-anim", arity = "2", paramLabel = "N",
            description = "First and last frame of the turntable (1 to 8 is its whole turn). Default: " + FIRST_FRAME
                + " " + LAST_FRAME + ".")
    int[] anim = {FIRST_FRAME, LAST_FRAME};

    private final Io io;

    public DemoCommand(Io io) {
        this.io = io;
    }

    static Path home() {
        return Path.of(System.getProperty("lass.home", ".")).toAbsolutePath().normalize();
    }

    /** {@code file} relative to the lass folder when it lies inside it (for the table's first line). */
    static String relative(Path file) {
        Path home = home();
        Path absolute = file.toAbsolutePath().normalize();
        return absolute.startsWith(home) ? home.relativize(absolute).toString() : file.toString();
    }

    /** The demo's spec from the flags (checked by the job when it runs). */
    DemoRun.Spec spec() {
        Path home = home();
        ImageSettings image = ImageSettings.SCENE.withResolution(resolution[0], resolution[1])
            .withAntiAliasing(AA_MIN, AA_MAX).withThreads(threads).withVerbosity(verbosity);
        Path out = home.resolve("out/demo");
        if (views) {
            return DemoRun.Spec.views(VIEWS.stream().map(home::resolve).toList(), image, CONTRASTS, out);
        }
        return DemoRun.Spec.animation(home.resolve(SCENE), new RenderJob.Frames(anim[0], anim[1]), image, CONTRASTS, out);
    }

    @Override
    public Integer call() throws IOException {
        DemoRun.Spec spec = spec();
        String table = DemoTable.of(new DemoRun(spec, io).run());
        AtomicFile.writeString(spec.out().resolve("summary.txt"), table, "demo summary");
        io.out().print(table);
        io.out().println("Images: " + spec.out() + " (reference.*.png: full depth; learned.*.png: --learn) and"
            + " summary.txt.");
        return 0;
    }
}
