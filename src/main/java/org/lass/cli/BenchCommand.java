package org.lass.cli;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import org.lass.io.AtomicFile;
import org.lass.bench.BenchRunner;
import org.lass.bench.Calibration;
import org.lass.bench.PaperTable;
import org.lass.render.ImageSettings;
import org.lass.render.Io;
import org.lass.render.TrainingSettings;
import org.lass.render.UsageException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code lass bench}: speed against error on one scene (see {@link BenchRunner}), the paper's
 * cross-validation table ({@code --paper-table}), or the per-query micro benchmark
 * ({@code --micro}, JMH).
 */
@Command(name = "bench", mixinStandardHelpOptions = true, separator = " ",
    description = "Speed against error: Sunflow's uniform and contrast sampling, lass's learned policy and the oracle, "
        + "side by side in one run.")
public final class BenchCommand implements Callable<Integer> {
    /** The bench's defaults are its runner's ({@link BenchRunner.Config}): the flags start from them and print them. */
    private static final BenchRunner.Config DEFAULTS = new BenchRunner.Config();

    @Parameters(index = "0", arity = "0..1", paramLabel = "SCENE", description = "Scene to measure (.sc, .sca, .scb, .java).")
    Path scene;

    @Option(names = "-aa", arity = "2", paramLabel = "MIN MAX", hideParamSyntax = true,
        description = "Anti-aliasing depths; aa MAX MAX is the reference. Default: ${DEFAULT-VALUE}.")
    int[] aa = {DEFAULTS.image.aaMin(), DEFAULTS.image.aaMax()};

    @Option(names = "-resolution", arity = "2", paramLabel = "W H", hideParamSyntax = true,
        description = "Image width and height. Default: ${DEFAULT-VALUE}.")
    int[] resolution = {DEFAULTS.image.width(), DEFAULTS.image.height()};

    @Option(names = "-filter", description = "Pixel filter. Default: ${DEFAULT-VALUE}.")
    String filter = DEFAULTS.image.filter();

    @Option(names = "-threads", description = "Render threads, 0 for one per core. Default: ${DEFAULT-VALUE}.")
    int threads = DEFAULTS.image.threads();

    @Option(names = "--out", paramLabel = "DIR", description = "Output folder. Default: out/bench/<scene name>.")
    Path out;

    @Option(names = "--repeats", description = "Timed renders per main point (median quoted). Default: ${DEFAULT-VALUE}.")
    int repeats = DEFAULTS.repeats;

    @Option(names = "--folds", description = "Cross-validation folds when training. Default: ${DEFAULT-VALUE}.")
    int folds = DEFAULTS.training.folds();

    @Option(names = "--max-instances",
        description = "Instances the trainer keeps (all positives, weighted negatives). Default: ${DEFAULT-VALUE}.")
    int maxInstances = DEFAULTS.training.maxInstances();

    @Option(names = "--quick", description = "The best of each kind only: J48 on class labels and REPTree on the label "
        + "score, context features (default: every feature set x model kind x weighting).")
    boolean quick;

    @Option(names = "--paper-table", description = "Write the paper's Figure 1 table (NB, DT, NB+, DT+ at depths 1 and 2) instead.")
    boolean paperTable;

    @Option(names = "--calibration", description = "Compare quality across the shipped scenes at one setting: Sunflow's "
        + "contrast 0.1 against each scene's T = 0.02 model in models/ (see scripts/train-models.sh).")
    boolean calibration;

    @Option(names = "--reuse", description = "Reuse study: models learned at 1/2 and 1/4 of the size, from another"
        + " camera and from another frame, against each target's own --learn model and Sunflow's contrast rule at"
        + " equal PSNR (gumbo_teapot family; -resolution sets the final size), and a general model of the other"
        + " shipped scenes on each bench scene (leave one out);"
        + " docs in --out (default out/bench/reuse).")
    boolean reuse;

    @Option(names = "--micro", description = "Run the JMH micro benchmark of one refine query (Weka against compiled J48).")
    boolean micro;

    @Option(names = "--spark", description = "Plain render against lass spark on local[1] and local[2], side by side"
        + " (default scene: scenes/gumbo_teapot.sc at -resolution), medians of --repeats rounds.")
    boolean spark;

    @Option(names = "--model", paramLabel = "MODEL", description = "With --micro: a lass J48 model to query (default: a synthetic tree).")
    Path model;

    /** The shipped scenes and the resolutions their models were trained at (scripts/train-models.sh). */
    static final String[][] CALIBRATION_SCENES = {
        {"gumbo_teapot.sc", "gumbo_teapot", "400", "225"},
        {"still_life.sc", "still_life", "400", "225"},
        {"flat_room.sc", "flat_room", "400", "225"},
        {"edges.sc", "edges", "160", "120"},
        {"textured_plane.sc", "textured_plane", "160", "120"},
        {"glass.sc", "glass", "160", "120"},
        {"spheres.java", "spheres", "160", "120"},
    };

    private final Io io;

    public BenchCommand(Io io) {
        this.io = io;
    }

    @Override
    public Integer call() throws Exception {
        if (micro) {
            List<String> args = new ArrayList<>(List.of("org.lass.bench.QueryBenchmark", "-rf", "text"));
            if (model != null) {
                if (!Files.isRegularFile(model)) {
                    throw new UsageException("model file not found: " + model);
                }
                args.addAll(List.of("-p", "model=" + model.toAbsolutePath()));
            }
            org.openjdk.jmh.Main.main(args.toArray(new String[0]));
            return 0;
        }
        if (reuse) {
            Path home = DemoCommand.home();
            int w = resolution[0];
            int h = resolution[1];
            Path folder = out != null ? out : home.resolve("out/bench/reuse");
            List<ReuseStudy.Row> rows = new ReuseStudy(io, home, folder.resolve("work"), w, h, threads).run();
            String md = ReuseStudy.markdown(rows, w, h);
            AtomicFile.writeString(folder.resolve("reuse.md"), md, "reuse study");
            io.out().print(md);
            return 0;
        }
        if (calibration) {
            Path home = DemoCommand.home();
            List<Calibration.SceneSpec> specs = new ArrayList<>();
            for (String[] s : CALIBRATION_SCENES) {
                specs.add(new Calibration.SceneSpec(home.resolve("scenes").resolve(s[0]),
                    home.resolve("models").resolve(s[1] + "-j48-t0.02.model"), Integer.parseInt(s[2]),
                    Integer.parseInt(s[3])));
            }
            String md = Calibration.markdown(Calibration.run(specs, io.err()));
            Path folder = out != null ? out : home.resolve("out/bench");
            Files.createDirectories(folder);
            AtomicFile.writeString(folder.resolve("calibration.md"), md, "calibration table");
            io.out().print(md);
            return 0;
        }
        if (spark) {
            Path sparkScene = scene != null ? scene : DemoCommand.home().resolve("scenes/gumbo_teapot.sc");
            if (!Files.isRegularFile(sparkScene)) {
                throw new UsageException("scene file not found: " + sparkScene);
            }
            Path folder = out != null ? out : DemoCommand.home().resolve("out/bench/spark");
            io.out().print(org.lass.spark.SparkBench.run(sparkScene, resolution[0], resolution[1], aa[0], aa[1], filter,
                repeats, folder, io.err()));
            return 0;
        }
        if (scene == null) {
            throw new UsageException("bench needs a SCENE (or --micro, or --calibration, or --spark)");
        }
        if (!Files.isRegularFile(scene)) {
            throw new UsageException("scene file not found: " + scene);
        }
        String name = scene.getFileName().toString().replaceFirst("\\.[^.]+$", "");
        Path folder = out != null ? out : DemoCommand.home().resolve("out/bench").resolve(name);
        if (paperTable) {
            List<PaperTable.Entry> entries = PaperTable.run(scene, resolution[0], resolution[1], filter, folds,
                maxInstances, folder.resolve("paper-table"), io.err());
            String md = PaperTable.markdown(entries);
            Files.createDirectories(folder);
            AtomicFile.writeString(folder.resolve("paper-table.md"), md, "paper table");
            io.out().print(md);
            return 0;
        }
        BenchRunner.Config c = new BenchRunner.Config();
        c.scene = scene;
        c.out = folder;
        c.image = ImageSettings.SCENE.withResolution(resolution[0], resolution[1]).withAntiAliasing(aa[0], aa[1])
            .withFilter(filter).withThreads(threads);
        TrainingSettings t = c.training;
        c.training = new TrainingSettings(t.classifier(), folds, t.seed(), t.balance(), maxInstances, t.selectJ48(),
            t.target(), t.features());
        c.repeats = repeats;
        if (quick) {
            c.models = BenchRunner.quickMatrix(c.levelScale, c.classThreshold);
        }
        new BenchRunner(c, io.err()).run();
        io.out().println("wrote " + folder.resolve("README.md") + ", results.csv, speed-vs-error.png, heatmaps/");
        return 0;
    }
}
