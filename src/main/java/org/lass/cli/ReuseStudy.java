package org.lass.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import java.util.function.DoubleBinaryOperator;
import java.util.function.ToDoubleFunction;

import org.lass.io.Sha256;
import org.lass.metrics.ErrorReport;
import org.lass.render.Checks;
import org.lass.render.ImageSettings;
import org.lass.render.Io;
import org.lass.render.LabelSettings;
import org.lass.render.Outputs;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.render.Rendered;
import org.lass.render.TrainingSettings;
import org.lass.sampling.Policies;
import org.lass.training.ArffSample;
import org.lass.training.RenderDefaults;
import org.lass.training.Trainer;
import org.lass.training.TrainerOptions;

/**
 * {@code lass bench --reuse}: does a model learned once carry over to the renders a user makes?
 * On the gumbo_teapot family at one final size, a model from another resolution (1/2, 1/4), from
 * another camera (the two view scenes) or from frame 1 of the turntable renders the target with
 * {@code --adaptive} at several cutoffs; so does the target's own {@code --learn} model. Both
 * curves and Sunflow's contrast rule (three thresholds) are read at contrast 0.1's PSNR (samples
 * per pixel, linear interpolation between measured points) and at its samples (PSNR). Samples
 * and PSNR are deterministic, so one render per point suffices; times are not compared here.
 *
 * <p>Scenes, leave one out: each bench scene (still_life, interior, gumbo_teapot) renders with a
 * general model trained ({@code lass train A B ...}) on the full-depth ARFFs of every other shipped
 * scene ({@link #GENERAL_SCENES}, as {@code scripts/general-model.sh} renders them), against its own
 * {@code --learn} model, both at {@link #SCENE_CUTOFFS}. The ARFFs are kept in the work folder and
 * rendered again only when a scene's files change.
 */
final class ReuseStudy {
    static final double[] CUTOFFS = {0.2, 0.35, 0.5, 0.65, 0.8};
    static final double[] CONTRASTS = {0.07, 0.1, 0.14};
    /** The scene rows go lower: a model of other scenes may need a low cutoff to reach the target's quality. */
    static final double[] SCENE_CUTOFFS = {0.02, 0.05, 0.1, 0.2, 0.35, 0.5, 0.65, 0.8};
    /** Cross-validation folds of the general ARFFs' by-product models: their report is not read, only the ARFF. */
    private static final int QUICK_FOLDS = 2;

    /**
     * A shipped scene of the general model and the size of its full-depth ARFF ({@code width} and
     * {@code height} null: the scene's own, which is smaller than 320x180).
     */
    record GeneralScene(String scene, Integer width, Integer height) {
    }

    /**
     * The shipped scenes of the general model; the same list as scripts/general-model.sh. Left out:
     * include files, gumbo_teapot's other views and the turntable (its set again), test variants.
     */
    static final List<GeneralScene> GENERAL_SCENES = List.of(
        new GeneralScene("scenes/edges.sc", null, null),
        new GeneralScene("scenes/glass.sc", null, null),
        new GeneralScene("scenes/textured_plane.sc", null, null),
        new GeneralScene("scenes/spheres.java", null, null),
        new GeneralScene("scenes/gumbo_teapot.sc", 320, 180),
        new GeneralScene("scenes/interior.sc", 320, 180),
        new GeneralScene("scenes/still_life.sc", 320, 180));

    /** A measured point: samples per pixel and PSNR against the target's full-depth render. */
    record Point(double samples, double psnr) {
    }

    /**
     * One comparison: a target render and the model sources tried on it; {@code reusedBest} is the
     * reused curve's point of highest PSNR (at cutoff {@code reusedBestCutoff}).
     */
    record Row(String kind, String target, String source, double ownAtPsnr, double reusedAtPsnr,
               double contrastSamples, double contrastPsnr, double ownPsnrAtSamples, double reusedPsnrAtSamples,
               Point reusedBest, double reusedBestCutoff) {
        double reuseRatio() {
            return reusedAtPsnr / ownAtPsnr;
        }
    }

    private final Io io;
    private final Path home;
    private final Path work;
    private final int width;
    private final int height;
    private final int threads;
    /** Full-depth references rendered in this run (gumbo_teapot's serves two parts). */
    private final java.util.Set<Path> referencesRendered = new java.util.HashSet<>();

    ReuseStudy(Io io, Path home, Path work, int width, int height, int threads) {
        this.io = io;
        this.home = home;
        this.work = work;
        this.width = width;
        this.height = height;
        this.threads = threads;
    }

    /** A target: a scene (and for the turntable a frame) rendered at a size. */
    private record Target(String label, String scene, Integer frame, int width, int height) {
    }

    List<Row> run() throws IOException {
        Files.createDirectories(work);
        List<Row> rows = new ArrayList<>();
        Target gumbo = new Target("gumbo_teapot", "scenes/gumbo_teapot.sc", null, width, height);
        Path own = learnModel(gumbo, width, height, "gumbo-own");
        Path half = learnModel(gumbo, width / 2, height / 2, "gumbo-half");
        Path quarter = learnModel(gumbo, width / 4, height / 4, "gumbo-quarter");
        rows.addAll(compare("resolution", gumbo, own, CUTOFFS, List.of(
            new String[] {"gumbo_teapot at " + width / 2 + "x" + height / 2 + " (1/2)", half.toString()},
            new String[] {"gumbo_teapot at " + width / 4 + "x" + height / 4 + " (1/4)", quarter.toString()})));
        for (String view : new String[] {"side", "high"}) {
            Target t = new Target("gumbo_view_" + view, "scenes/gumbo_view_" + view + ".sc", null, width, height);
            rows.addAll(compare("view", t, learnModel(t, width, height, "view-" + view), CUTOFFS, List.<String[]>of(
                new String[] {"gumbo_teapot (another camera)", own.toString()})));
        }
        for (int frame : new int[] {3, 6}) {
            Target t = new Target("turntable frame " + frame, "scenes/turntable.java", frame, width, height);
            // Frame 1 of the turntable is gumbo_teapot's view, byte for byte (AnimationTest): its model is `own`.
            rows.addAll(compare("frame", t, learnModel(t, width, height, "frame-" + frame), CUTOFFS, List.<String[]>of(
                new String[] {"turntable frame 1", own.toString()})));
        }
        rows.addAll(scenes(own));
        return rows;
    }

    /** Leave one out: each bench scene with a general model of all the other shipped scenes. */
    private List<Row> scenes(Path gumboOwn) throws IOException {
        List<Path> arffs = new ArrayList<>();
        for (GeneralScene s : GENERAL_SCENES) {
            arffs.add(generalArff(s));
        }
        List<Row> rows = new ArrayList<>();
        Target[] targets = {
            new Target("still_life", "scenes/still_life.sc", null, 320, 180),
            new Target("interior", "scenes/interior.sc", null, 640, 360),
            new Target("gumbo_teapot", "scenes/gumbo_teapot.sc", null, width, height),
        };
        for (Target t : targets) {
            List<Path> others = new ArrayList<>();
            List<String> names = new ArrayList<>();
            for (int i = 0; i < GENERAL_SCENES.size(); i++) {
                String scene = GENERAL_SCENES.get(i).scene();
                if (!scene.equals(t.scene())) {
                    others.add(arffs.get(i));
                    names.add(Path.of(scene).getFileName().toString());
                }
            }
            Path model = work.resolve("general-without-" + t.label() + ".model");
            io.err().println("[reuse] general model without " + t.label() + " <- " + names.size() + " ARFFs");
            // lass train's defaults, with REPTree weighted by node count (scripts/general-model.sh's recipe).
            TrainerOptions opts = Checks.trainerOptions(RenderDefaults.LEARN_CLASSIFIER, RenderDefaults.FOLDS, RenderDefaults.SEED,
                RenderDefaults.TRAIN_MAX_INSTANCES, RenderDefaults.BALANCE, false, RenderDefaults.CUTOFF,
                ArffSample.targetOf(others.get(0)));
            Trainer.trainFromArffs(others, model, opts, null);
            Path own = t.width() == width && t.height() == height && t.scene().equals("scenes/gumbo_teapot.sc") ? gumboOwn
                : learnModel(t, t.width(), t.height(), t.label() + "-own");
            rows.addAll(compare("scene", t, own, SCENE_CUTOFFS, List.<String[]>of(new String[] {
                "general, the " + names.size() + " other scenes (" + String.join(", ", names) + ")", model.toString()})));
        }
        return rows;
    }

    /**
     * A scene's full-depth ARFF for the general model, rendered unless the work folder holds it for
     * the same job and files: the stamp is the job's settings (its records' values) and the files' hash.
     */
    private Path generalArff(GeneralScene spec) throws IOException {
        Path scene = home.resolve(spec.scene());
        String name = scene.getFileName().toString().replaceFirst("\\.[^.]*$", "");
        Path folder = work.resolve("general");
        Path arff = folder.resolve(name + ".arff.gz");
        Path stamp = folder.resolve(name + ".stamp");
        // render --learn's labels and features; the per-scene model is a by-product.
        ImageSettings image = ImageSettings.SCENE.withAntiAliasing(0, 2).withThreads(threads).withVerbosity(0);
        if (spec.width() != null) {
            image = image.withResolution(spec.width(), spec.height());
        }
        RenderJob job = RenderJob.of(scene).withImage(image)
            .withPolicy(new PolicyChoice.Train(folder.resolve(name + ".model"), null))
            .withLabels(new LabelSettings(RenderDefaults.LABEL, RenderDefaults.LEARN_THRESHOLD, RenderDefaults.LEVEL_SCALE))
            .withTraining(new TrainingSettings(RenderDefaults.LEARN_CLASSIFIER, QUICK_FOLDS, RenderDefaults.SEED,
                RenderDefaults.BALANCE, RenderDefaults.LEARN_MAX_INSTANCES, false, null, RenderDefaults.FEATURES))
            .withOutputs(new Outputs(null, null, null, null, arff));
        String key = String.join("\n", job.image().toString(), job.policy().toString(), job.labels().toString(),
            job.training().toString(), job.outputs().toString(), filesHash(scene));
        if (Files.isRegularFile(arff) && Files.isRegularFile(stamp) && Files.readString(stamp).equals(key)) {
            return arff;
        }
        Files.createDirectories(folder);
        io.err().println("[reuse] full-depth ARFF of " + spec.scene());
        PrintStream nowhere = new PrintStream(PrintStream.nullOutputStream());
        job.renderOne(new Io(nowhere, nowhere));
        org.lass.io.AtomicFile.writeString(stamp, key, "ARFF stamp");
        return arff;
    }

    /** SHA-256 of a scene and of what it may read beside it (include files, textures). */
    private static String filesHash(Path scene) throws IOException {
        List<Path> files = new ArrayList<>(List.of(scene));
        try (var list = Files.list(scene.getParent())) {
            list.filter(f -> f.getFileName().toString().endsWith("_part.sc")).sorted().forEach(files::add);
        }
        Path textures = scene.getParent().resolve("textures");
        if (Files.isDirectory(textures)) {
            try (var list = Files.list(textures)) {
                list.filter(Files::isRegularFile).sorted().forEach(files::add);
            }
        }
        java.security.MessageDigest digest = Sha256.digest();
        for (Path f : files) {
            digest.update(f.getFileName().toString().getBytes(StandardCharsets.UTF_8));
            digest.update(Files.readAllBytes(f));
        }
        return Sha256.hex(digest);
    }

    private Path learnModel(Target t, int w, int h, String name) {
        Path model = work.resolve(name + ".model");
        io.err().println("[reuse] --learn " + t.label() + " at " + w + "x" + h + " -> " + model.getFileName());
        render(t, w, h, new PolicyChoice.Learn(null, null, null), new Outputs(null, null, null, model, null));
        return model;
    }

    private List<Row> compare(String kind, Target t, Path ownModel, double[] cutoffs, List<String[]> sources) {
        int width = t.width();
        int height = t.height();
        Path reference = work.resolve(t.label().replace(' ', '-') + "-" + width + "x" + height + "-reference.png");
        io.err().println("[reuse] " + t.label() + ": full-depth reference, contrast curve, own model curve");
        if (referencesRendered.add(reference)) {
            render(t, width, height, new PolicyChoice.BuiltIn(Policies.FULL), Outputs.NONE.withImage(reference));
        }
        List<Point> contrast = new ArrayList<>();
        Point atTenth = null;
        for (double c : CONTRASTS) {
            // As the command line parses -contrast: the decimal text to a float.
            Point p = point(render(t, width, height, ImageSettings.SCENE.withSampler("bucket")
                .withContrast(Float.parseFloat(Double.toString(c))), new PolicyChoice.Stock(),
                Outputs.NONE.withReference(reference)));
            contrast.add(p);
            if (c == 0.1) {
                atTenth = p;
            }
        }
        List<Point> ownCurve = curve(t, ownModel, reference, cutoffs);
        List<Row> rows = new ArrayList<>();
        for (String[] source : sources) {
            io.err().println("[reuse] " + t.label() + " with the model of " + source[0]);
            List<Point> reused = curve(t, Path.of(source[1]), reference, cutoffs);
            int best = 0;
            for (int i = 1; i < reused.size(); i++) {
                best = reused.get(i).psnr() > reused.get(best).psnr() ? i : best;
            }
            rows.add(new Row(kind, t.label() + (kind.equals("scene") ? " " + width + "x" + height : ""), source[0],
                samplesAt(ownCurve, atTenth.psnr()), samplesAt(reused, atTenth.psnr()), atTenth.samples(), atTenth.psnr(),
                psnrAt(ownCurve, atTenth.samples()), psnrAt(reused, atTenth.samples()), reused.get(best), cutoffs[best]));
        }
        return rows;
    }

    private List<Point> curve(Target t, Path model, Path reference, double[] cutoffs) {
        List<Point> points = new ArrayList<>();
        for (double c : cutoffs) {
            points.add(point(render(t, t.width(), t.height(), new PolicyChoice.Learned(model, c, null),
                Outputs.NONE.withReference(reference))));
        }
        return points;
    }

    /** A render of the target at {@code w} x {@code h}, aa 0 2, with {@code policy}; its last frame's result. */
    private Rendered render(Target t, int w, int h, PolicyChoice policy, Outputs outputs) {
        return render(t, w, h, ImageSettings.SCENE, policy, outputs);
    }

    private Rendered render(Target t, int w, int h, ImageSettings base, PolicyChoice policy, Outputs outputs) {
        RenderJob job = RenderJob.of(home.resolve(t.scene())).withImage(base.withResolution(w, h).withAntiAliasing(0, 2)
            .withThreads(threads).withVerbosity(0)).withPolicy(policy).withOutputs(outputs);
        if (t.frame() != null) {
            job = job.withFrames(new RenderJob.Frames(t.frame(), t.frame()));
        }
        List<Rendered> results = job.render(new Io(new PrintStream(PrintStream.nullOutputStream()), io.err()), null,
            r -> { }, true);
        return results.get(results.size() - 1);
    }

    /** PSNR of a render equal to its reference (infinite), as the curves read it. */
    static final double EQUAL_PSNR = 100;

    private static Point point(Rendered r) {
        double samples = r.render().samples().primarySamplesPerPixel();
        ErrorReport error = r.error();
        if (error == null) {
            return new Point(samples, Double.NaN);
        }
        return new Point(samples, Double.isInfinite(error.psnr()) ? EQUAL_PSNR : error.psnr());
    }

    /** Samples per pixel at a PSNR, interpolated along the curve (by PSNR); NaN outside the measured range. */
    static double samplesAt(List<Point> curve, double psnr) {
        return interpolate(curve, Point::psnr, Point::samples, psnr, Math::min);
    }

    /** PSNR at a number of samples per pixel, interpolated along the curve (by samples); NaN outside. */
    static double psnrAt(List<Point> curve, double samples) {
        return interpolate(curve, Point::samples, Point::psnr, samples, Math::max);
    }

    /**
     * {@code y} at {@code x = at} on the curve's points sorted by {@code x}, linear between neighbours;
     * where two neighbours share that {@code x}, {@code tie} of their {@code y}. NaN outside the range.
     */
    private static double interpolate(List<Point> curve, ToDoubleFunction<Point> x, ToDoubleFunction<Point> y,
                                      double at, DoubleBinaryOperator tie) {
        List<Point> sorted = new ArrayList<>(curve);
        sorted.sort(Comparator.comparingDouble(x));
        for (int i = 1; i < sorted.size(); i++) {
            double xa = x.applyAsDouble(sorted.get(i - 1));
            double xb = x.applyAsDouble(sorted.get(i));
            double ya = y.applyAsDouble(sorted.get(i - 1));
            double yb = y.applyAsDouble(sorted.get(i));
            if (at >= xa && at <= xb) {
                return xb == xa ? tie.applyAsDouble(ya, yb) : ya + (yb - ya) * (at - xa) / (xb - xa);
            }
        }
        return Double.NaN;
    }

    static String markdown(List<Row> rows, int width, int height) {
        StringBuilder md = new StringBuilder();
        md.append("# Reuse: one model, other resolutions, views, frames and scenes\n\n");
        md.append(String.format(Locale.ROOT, "Written by `./lass bench --reuse` (final size %dx%d, aa 0 2, gaussian)."
            + " Each target is rendered with its own `--learn` model and with a model learned elsewhere, both through"
            + " `--adaptive` at cutoffs %s, and with Sunflow's bucket sampler at contrast %s. Curves are read at"
            + " contrast 0.1's PSNR (samples per pixel) and at its samples (PSNR), by linear interpolation between"
            + " measured points (n/a: outside the measured range).%n%n", width, height, Arrays.toString(CUTOFFS),
            Arrays.toString(CONTRASTS)));
        md.append("| kind | target | model from | contrast 0.1 | own model at its PSNR | reused at its PSNR |"
            + " reused / own | own vs contrast | PSNR at contrast's samples: own / reused |\n");
        md.append("|---|---|---|---|---|---|---|---|---|\n");
        for (Row r : rows) {
            md.append(String.format(Locale.ROOT, "| %s | %s | %s | %.3f spp, %.2f dB | %s | %s | %s | %s | %s / %s |%n",
                r.kind(), r.target(), r.source(), r.contrastSamples(), r.contrastPsnr(), spp(r.ownAtPsnr()),
                spp(r.reusedAtPsnr()), ratio(r.reusedAtPsnr(), r.ownAtPsnr()), ratio(r.ownAtPsnr(), r.contrastSamples()),
                db(r.ownPsnrAtSamples()), db(r.reusedPsnrAtSamples())));
        }
        md.append("\nTarget: reused / own at most 1.05 (5% more samples than the scene's own model at equal PSNR).\n");
        List<Row> scenes = rows.stream().filter(r -> r.kind().equals("scene")).toList();
        if (!scenes.isEmpty()) {
            md.append(String.format(Locale.ROOT, "%n## Scenes: a general model, leave one out%n%nEach bench scene rendered"
                + " with a general model trained (`lass train A B ...`, REPTree, balance weight, context features, class"
                + " labels at T 0.05, level scale 2) on full-depth ARFFs of the other shipped scenes (320x180 or smaller,"
                + " aa 0 2, as `scripts/general-model.sh`), never on the target; own model and general model both at"
                + " cutoffs %s. The general model's best point is its highest PSNR on that list. A render equal to"
                + " its full-depth reference (infinite PSNR) is read as " + (int) EQUAL_PSNR + " dB.%n%n",
                Arrays.toString(SCENE_CUTOFFS)));
            md.append("| target | contrast 0.1 | own model at its PSNR | general at its PSNR | general / own |"
                + " general / contrast | PSNR at contrast's samples: own / general | general's best point |\n");
            md.append("|---|---|---|---|---|---|---|---|\n");
            for (Row r : scenes) {
                md.append(String.format(Locale.ROOT, "| %s | %.3f spp, %.2f dB | %s | %s | %s | %s | %s / %s |"
                        + " %.2f dB at %.3f spp (cutoff %s) |%n", r.target(), r.contrastSamples(), r.contrastPsnr(),
                    spp(r.ownAtPsnr()), spp(r.reusedAtPsnr()), ratio(r.reusedAtPsnr(), r.ownAtPsnr()),
                    ratio(r.reusedAtPsnr(), r.contrastSamples()), db(r.ownPsnrAtSamples()), db(r.reusedPsnrAtSamples()),
                    r.reusedBest().psnr(), r.reusedBest().samples(), r.reusedBestCutoff()));
            }
            md.append("\nModels from: ").append(String.join("; ", scenes.stream().map(r -> r.target() + ": "
                + r.source()).toList())).append(".\n");
        }
        return md.toString();
    }

    private static String spp(double v) {
        return Double.isNaN(v) ? "n/a" : String.format(Locale.ROOT, "%.3f spp", v);
    }

    private static String ratio(double a, double b) {
        return Double.isNaN(a) || Double.isNaN(b) ? "n/a" : String.format(Locale.ROOT, "%.3fx", a / b);
    }

    private static String db(double v) {
        return Double.isNaN(v) ? "n/a" : String.format(Locale.ROOT, "%.2f dB", v);
    }
}
