package org.lass.cli;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.lass.bench.EqualPsnr;
import org.lass.image.ImageBuffer;
import org.lass.image.ImageIo;
import org.lass.metrics.ErrorMetrics;
import org.lass.render.ImageSettings;
import org.lass.render.Io;
import org.lass.render.Outputs;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.render.RenderResult;
import org.lass.render.Rendered;
import org.lass.sampling.FullDepthStore;
import org.lass.sampling.Policies;
import org.lass.sampling.RenderSession;
import org.lass.sampling.SunflowDefaults;

/**
 * What {@code lass demo} renders and measures, typed: an animation's frames with {@code --learn} (the
 * first frame learns, later frames reuse its model), placed frame by frame on Sunflow's rule's own
 * front at equal PSNR ({@link EqualPsnr}).
 *
 * <p>Per frame, in this order: a full-depth render (the reference, written as a PNG, its grids recorded);
 * the rule at every swept contrast replayed from those grids (exact samples and pixels, nothing
 * traced: lass's contrast policy decides as Sunflow's bucket sampler does). Then {@code --learn} over
 * all frames, one job, each frame followed at once by Sunflow's own bucket sampler, really rendered and
 * timed, at the two swept contrasts that bracket that frame's lass PSNR (the rule's time at equal PSNR
 * needs real renders; their samples and PSNR are checked against the replays). Views of a set instead:
 * each a {@code --learn} render with a model store, the same way. Every figure is read from the jobs' typed
 * results; lass's time and samples include its probe, patches, training and match.
 */
final class DemoRun {
    /**
     * One image of the demo: a frame of an animated scene, or one scene's image (a view of a set).
     *
     * @param label its name in the table and its files' ({@code 0003} for frame 3, else the scene's name)
     * @param frame the frame ({@code -anim F F}), or null for the scene's one image
     */
    record Shot(String label, Path scene, Integer frame) {
        /** What the demo's progress lines call it: "frame 3", or the scene's name. */
        String describe() {
            return frame == null ? label : "frame " + frame;
        }

        /** A job of this shot with {@code policy}. */
        RenderJob job(ImageSettings settings, PolicyChoice policy, Outputs outputs) {
            RenderJob job = RenderJob.of(scene).withImage(settings).withPolicy(policy).withOutputs(outputs);
            return frame == null ? job : job.withFrames(new RenderJob.Frames(frame, frame));
        }
    }

    /**
     * What to render.
     *
     * @param scene the animated scene, or null for views
     * @param frames the animation's frames (with {@code scene}), or null for views
     * @param views the scenes of one set, each one image (without {@code scene}): the first learns with
     *     a model store ({@code --store}), the others take the stored model
     * @param image the image settings every render shares (size, anti-aliasing depths, threads, log)
     * @param contrasts the rule's sweep: Sunflow's {@code -contrast} thresholds
     * @param out the folder the images go to
     */
    record Spec(Path scene, RenderJob.Frames frames, List<Path> views, ImageSettings image, List<Float> contrasts,
                Path out) {
        Spec {
            views = views == null ? List.of() : List.copyOf(views);
            contrasts = List.copyOf(contrasts);
            if ((scene == null || frames == null) == views.isEmpty()) {
                throw new IllegalArgumentException("a demo renders an animation's frames or a set's views, not both");
            }
            if (contrasts.size() < 2) {
                throw new IllegalArgumentException("a sweep needs at least two contrasts, got " + contrasts);
            }
        }

        /** An animation's frames {@code frames} of {@code scene}. */
        static Spec animation(Path scene, RenderJob.Frames frames, ImageSettings image, List<Float> contrasts, Path out) {
            return new Spec(scene, frames, null, image, contrasts, out);
        }

        /** Views of one set, one image each, one model learned on the first and stored for the others. */
        static Spec views(List<Path> views, ImageSettings image, List<Float> contrasts, Path out) {
            return new Spec(null, null, views, image, contrasts, out);
        }

        boolean animated() {
            return views.isEmpty();
        }

        /** The images rendered, in order. */
        List<Shot> shots() {
            List<Shot> shots = new ArrayList<>();
            if (animated()) {
                for (int f = frames.start(); f <= frames.end(); f++) {
                    shots.add(new Shot(String.format(Locale.ROOT, "%04d", f), scene, f));
                }
            } else {
                for (Path v : views) {
                    String name = v.getFileName().toString();
                    shots.add(new Shot(name.substring(0, name.lastIndexOf('.') < 0 ? name.length()
                        : name.lastIndexOf('.')), v, null));
                }
            }
            return shots;
        }

        /** {@code name} for {@code shot} in the output folder, e.g. {@code reference.0003.png}. */
        Path file(String name, Shot shot) {
            return out.resolve(name + "." + shot.label() + ".png");
        }

        /** The model store of a views demo, emptied when it starts. */
        Path store() {
            return out.resolve("store");
        }
    }

    /** One render's figures: wall seconds, primary samples per pixel, PSNR against the reference (NaN: none). */
    record Measured(double seconds, double samplesPerPixel, double psnr) {
        static Measured of(RenderResult r) {
            RenderResult.Reference ref = r.reference();
            return new Measured(r.wallTimeSeconds(), r.samples().primarySamplesPerPixel(),
                ref == null ? Double.NaN : ref.error().psnr());
        }
    }

    /**
     * What {@code --learn} did on an image: learned a model (the first), reused one (an earlier frame's,
     * or the store's), or rendered with the rule (its probe or its match found the model would not pay).
     */
    enum Learning {
        LEARNED("learned its model"), REUSED("reused the model"), RULE("fell back to the rule");

        final String words;

        Learning(String words) {
            this.words = words;
        }

        static Learning of(RenderResult r) {
            RenderResult.Learning l = r.lass() == null ? null : r.lass().learning();
            if (l == null || l.outcome() != RenderResult.Outcome.LEARNED) {
                return RULE;
            }
            boolean storeHit = r.lass().stored() != null && r.lass().stored().hit();
            return l.reuse() != null || storeHit ? REUSED : LEARNED;
        }
    }

    /**
     * One image's figures.
     *
     * @param shot the frame or view
     * @param sweep the rule's sweep on this image, replayed (exact samples and PSNR)
     * @param bracket where lass's PSNR lies on the sweep's front, or null outside it
     * @param ruleLow the real render of the rule at the bracket's lower contrast (null without a bracket)
     * @param ruleHigh the real render at its higher one (the same render when the bracket is one point)
     */
    record Frame(Shot shot, Measured reference, Measured lass, Learning learning, List<EqualPsnr.Point> sweep,
                 EqualPsnr.Bracket bracket, Measured ruleLow, Measured ruleHigh) {
        Frame {
            sweep = List.copyOf(sweep);
        }

        /** The rule's samples per pixel at lass's PSNR (NaN outside the sweep). */
        double ruleSamples() {
            return bracket == null ? Double.NaN : bracket.samplesPerPixel();
        }

        /** The rule's wall seconds at lass's PSNR, interpolated between its two real renders (NaN outside). */
        double ruleSeconds() {
            return bracket == null ? Double.NaN : bracket.interpolate(ruleLow.seconds(), ruleHigh.seconds());
        }
    }

    /**
     * The whole demo.
     *
     * @param frames each image's figures, in order
     * @param replayMismatches real rule renders whose samples or PSNR differ from their replay (should be none)
     * @param wallSeconds the demo's own wall time, every render included
     * @param cpuSeconds the CPU time this JVM spent meanwhile (NaN when the JVM does not say): on a machine
     *     others load, the demo's wall time on its own cores is about this over the thread count, or more
     * @param loadAtStart the machine's one-minute load average when the demo started (negative: unknown)
     * @param loadAtEnd the same when it ended: with the core count, how contended its times are
     */
    record Result(Spec spec, List<Frame> frames, List<String> replayMismatches, double wallSeconds, double cpuSeconds,
                  double loadAtStart, double loadAtEnd) {
        Result {
            frames = List.copyOf(frames);
            replayMismatches = List.copyOf(replayMismatches);
        }

        /** Whether every image's PSNR lies on the rule's front (else there is no whole-run figure at equal PSNR). */
        boolean allBracketed() {
            return frames.stream().allMatch(f -> f.bracket() != null);
        }

        double lassSamples() {
            return frames.stream().mapToDouble(f -> f.lass().samplesPerPixel()).sum();
        }

        double lassSeconds() {
            return frames.stream().mapToDouble(f -> f.lass().seconds()).sum();
        }

        /** The rule's samples per pixel at each image's PSNR, summed over the images (NaN if one is outside). */
        double ruleSamples() {
            return frames.stream().mapToDouble(Frame::ruleSamples).sum();
        }

        double ruleSeconds() {
            return frames.stream().mapToDouble(Frame::ruleSeconds).sum();
        }

        /** lass's samples over the rule's at equal per-image PSNR, the whole run. */
        double samplesRatio() {
            return lassSamples() / ruleSamples();
        }

        double timeRatio() {
            return lassSeconds() / ruleSeconds();
        }
    }

    private final Spec spec;
    private final Io io;

    DemoRun(Spec spec, Io io) {
        this.spec = spec;
        this.io = io;
    }

    Result run() throws IOException {
        long start = System.nanoTime();
        double cpuStart = processCpuSeconds();
        double loadAtStart = java.lang.management.ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage();
        Files.createDirectories(spec.out());
        List<Shot> shots = spec.shots();
        int n = shots.size();
        Map<Shot, Measured> references = new HashMap<>();
        Map<Shot, List<EqualPsnr.Point>> sweeps = new HashMap<>();
        for (Shot shot : shots) {
            step(shot.describe() + ": full depth (the reference), then the rule at " + spec.contrasts().size()
                + " contrasts replayed from its samples");
            FullDepthStore store = new FullDepthStore();
            Rendered full = render(shot.job(spec.image(), new PolicyChoice.Prepared(
                RenderSession.builtIn(Policies.FULL, null).addObserver(store)), Outputs.NONE));
            Path reference = spec.file("reference", shot);
            ImageIo.writePng(full.image().toWrittenImage().toDisplayImage(), reference);
            // Measured against the PNG as written, as every job with --reference is.
            ImageBuffer referencePixels = ImageIo.readBuffer(reference);
            references.put(shot, new Measured(full.render().wallTimeSeconds(),
                full.render().lass().gridSamplesPerPixel(), Double.NaN));
            List<EqualPsnr.Point> sweep = new ArrayList<>();
            for (float c : spec.contrasts()) {
                Rendered replay = render(shot.job(spec.image().withContrast(c), new PolicyChoice.Prepared(
                    RenderSession.builtIn(Policies.CONTRAST, null).replayFrom(store)), Outputs.NONE));
                double psnr = ErrorMetrics.compare(replay.image().toWrittenImage(), referencePixels).psnr();
                sweep.add(new EqualPsnr.Point(c, psnr, replay.render().lass().gridSamplesPerPixel()));
            }
            sweeps.put(shot, sweep);
        }

        // Each lass image is followed at once by the rule's timed renders at the contrasts that bracket
        // its PSNR, so lass and the rule it is compared with run side by side in time, under the same load.
        List<Frame> frames = new ArrayList<>();
        List<String> mismatches = new ArrayList<>();
        PolicyChoice learn = new PolicyChoice.Learn(null, null, null);
        if (spec.animated()) {
            step("lass --learn over " + n + " frames (the first learns, later frames reuse its model; probe, patches,"
                + " training and match included), each frame followed by Sunflow's bucket sampler at the two contrasts"
                + " that bracket its PSNR, timed");
            RenderJob job = RenderJob.of(spec.scene()).withFrames(spec.frames()).withImage(spec.image()).withPolicy(learn)
                .withOutputs(new Outputs(spec.out().resolve("learned.#.png"), null,
                    spec.out().resolve("reference.#.png"), null, null));
            job.render(io, null, r -> {
                Shot shot = shots.get(frames.size());
                frames.add(place(shot, r.render(), references.get(shot), sweeps.get(shot), mismatches));
            }, false);
        } else {
            // A fresh store: the first view learns and stores its model, the others take it (no training).
            deleteStore();
            step("lass --learn --store on " + n + " views (the first learns, the others match the stored model), each"
                + " followed by Sunflow's bucket sampler at the two contrasts that bracket its PSNR, timed");
            for (Shot shot : shots) {
                RenderResult lass = render(shot.job(spec.image(), learn, new Outputs(spec.file("learned", shot), null,
                    spec.file("reference", shot), null, null, spec.store()))).render();
                frames.add(place(shot, lass, references.get(shot), sweeps.get(shot), mismatches));
            }
        }
        if (frames.size() != n) {
            throw new IllegalStateException("--learn rendered " + frames.size() + " of " + n + " images");
        }
        return new Result(spec, frames, mismatches, (System.nanoTime() - start) / 1e9, processCpuSeconds() - cpuStart,
            loadAtStart, java.lang.management.ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage());
    }

    /**
     * {@code shot}'s lass render on the rule's front: the bracket of its PSNR on the replayed sweep,
     * and the rule really rendered (timed) at the bracket's two contrasts; a real render whose samples or
     * PSNR differ from its replay is noted in {@code mismatches}.
     */
    private Frame place(Shot shot, RenderResult lassResult, Measured reference, List<EqualPsnr.Point> sweep,
                        List<String> mismatches) {
        Measured lass = Measured.of(lassResult);
        EqualPsnr.Bracket bracket = EqualPsnr.at(sweep, lass.psnr()).orElse(null);
        Measured low = null;
        Measured high = null;
        if (bracket != null) {
            Map<Float, Measured> real = new HashMap<>();
            for (EqualPsnr.Point p : List.of(bracket.low(), bracket.high())) {
                if (!real.containsKey(p.contrast())) {
                    Measured m = stock(shot, p.contrast());
                    real.put(p.contrast(), m);
                    if (m.samplesPerPixel() != p.samplesPerPixel() || m.psnr() != p.psnr()) {
                        mismatches.add(String.format(Locale.ROOT, "%s contrast %s: rendered %.4f spp %.3f dB,"
                            + " replayed %.4f spp %.3f dB", shot.label(), p.contrast(), m.samplesPerPixel(), m.psnr(),
                            p.samplesPerPixel(), p.psnr()));
                    }
                }
            }
            low = real.get(bracket.low().contrast());
            high = real.get(bracket.high().contrast());
        }
        return new Frame(shot, reference, lass, Learning.of(lassResult), sweep, bracket, low, high);
    }

    /** This JVM's CPU time so far, all threads, or NaN when the platform does not say. */
    static double processCpuSeconds() {
        if (java.lang.management.ManagementFactory.getOperatingSystemMXBean()
            instanceof com.sun.management.OperatingSystemMXBean os) {
            long nanos = os.getProcessCpuTime();
            return nanos < 0 ? Double.NaN : nanos / 1e9;
        }
        return Double.NaN;
    }

    /** Sunflow's own bucket sampler at {@code contrast} on {@code shot}, against its reference. */
    private Measured stock(Shot shot, float contrast) {
        ImageSettings stock = spec.image().withSampler(SunflowDefaults.SAMPLER).withContrast(contrast);
        return Measured.of(render(shot.job(stock, new PolicyChoice.Stock(),
            Outputs.NONE.withReference(spec.file("reference", shot)))).render());
    }

    /** Empties the views demo's model store (an earlier demo's entry would make the first view a hit). */
    private void deleteStore() throws IOException {
        Path store = spec.store();
        if (Files.isDirectory(store)) {
            try (var files = Files.walk(store)) {
                for (Path p : files.sorted(java.util.Comparator.reverseOrder()).toList()) {
                    Files.delete(p);
                }
            }
        }
    }

    private Rendered render(RenderJob job) {
        Rendered r = job.renderOne(io);
        if (r == null) {
            throw new IllegalStateException("the render of " + job.scene() + " stopped");
        }
        return r;
    }

    private void step(String what) {
        io.err().println("[demo] " + what + " ...");
    }
}
