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
 * traced: lass's contrast policy decides as Sunflow's bucket sampler does); then {@code --learn}
 * over all frames, one job; then Sunflow's own bucket sampler, really rendered and timed, at the two
 * swept contrasts that bracket each lass frame's PSNR (the rule's time at equal PSNR needs real renders;
 * their samples and PSNR are checked against the replays). Every figure is read from the jobs' typed
 * results; lass's time and samples include its probe, patches, training and match.
 */
final class DemoRun {
    /**
     * What to render.
     *
     * @param scene the scene (an animated {@code .java} scene, or any scene for one frame)
     * @param frames the frames (an animated scene's), or null for the scene's one image
     * @param image the image settings every render shares (size, anti-aliasing depths, threads, log)
     * @param contrasts the rule's sweep: Sunflow's {@code -contrast} thresholds
     * @param out the folder the images go to
     */
    record Spec(Path scene, RenderJob.Frames frames, ImageSettings image, List<Float> contrasts, Path out) {
        Spec {
            contrasts = List.copyOf(contrasts);
            if (contrasts.size() < 2) {
                throw new IllegalArgumentException("a sweep needs at least two contrasts, got " + contrasts);
            }
        }

        /** The frame numbers rendered, in order ({@code SceneLoader}'s default frame's number once for null frames). */
        List<Integer> frameNumbers() {
            List<Integer> numbers = new ArrayList<>();
            if (frames == null) {
                numbers.add(1);
            } else {
                for (int f = frames.start(); f <= frames.end(); f++) {
                    numbers.add(f);
                }
            }
            return numbers;
        }

        /** {@code name} for frame {@code f} in the output folder: {@code name.0003.png}, or {@code name.png} without frames. */
        Path file(String name, int f) {
            return out.resolve(frames == null ? name + ".png" : String.format(Locale.ROOT, "%s.%04d.png", name, f));
        }

        /** The pattern of {@link #file} for a whole job's frames ({@code #}: the frame number). */
        Path pattern(String name) {
            return out.resolve(frames == null ? name + ".png" : name + ".#.png");
        }

        /** A job of this spec's scene and image with {@code policy}, for frame {@code f} alone ({@code -anim F F}). */
        RenderJob frameJob(int f, ImageSettings settings, PolicyChoice policy, Outputs outputs) {
            RenderJob job = RenderJob.of(scene).withImage(settings).withPolicy(policy).withOutputs(outputs);
            return frames == null ? job : job.withFrames(new RenderJob.Frames(f, f));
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

    /** What {@code --learn} did on a frame: learned (frame 1), reused an earlier frame's model, or fell back to the rule. */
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
            return l.reuse() != null ? REUSED : LEARNED;
        }
    }

    /**
     * One frame's figures.
     *
     * @param sweep the rule's sweep on this frame, replayed (exact samples and PSNR)
     * @param bracket where lass's PSNR lies on the sweep's front, or null outside it
     * @param ruleLow the real render of the rule at the bracket's lower contrast (null without a bracket)
     * @param ruleHigh the real render at its higher one (the same render when the bracket is one point)
     */
    record Frame(int frame, Measured reference, Measured lass, Learning learning, List<EqualPsnr.Point> sweep,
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
     * @param frames each frame's figures, in order
     * @param replayMismatches real rule renders whose samples or PSNR differ from their replay (should be none)
     * @param wallSeconds the demo's own wall time, every render included
     */
    record Result(Spec spec, List<Frame> frames, List<String> replayMismatches, double wallSeconds) {
        Result {
            frames = List.copyOf(frames);
            replayMismatches = List.copyOf(replayMismatches);
        }

        /** Whether every frame's PSNR lies on the rule's front (else there is no whole-run figure at equal PSNR). */
        boolean allBracketed() {
            return frames.stream().allMatch(f -> f.bracket() != null);
        }

        double lassSamples() {
            return frames.stream().mapToDouble(f -> f.lass().samplesPerPixel()).sum();
        }

        double lassSeconds() {
            return frames.stream().mapToDouble(f -> f.lass().seconds()).sum();
        }

        /** The rule's samples per pixel at each frame's PSNR, summed over the frames (NaN if one is outside). */
        double ruleSamples() {
            return frames.stream().mapToDouble(Frame::ruleSamples).sum();
        }

        double ruleSeconds() {
            return frames.stream().mapToDouble(Frame::ruleSeconds).sum();
        }

        /** lass's samples over the rule's at equal per-frame PSNR, the whole run. */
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
        Files.createDirectories(spec.out());
        List<Integer> numbers = spec.frameNumbers();
        int n = numbers.size();
        Map<Integer, Measured> references = new HashMap<>();
        Map<Integer, List<EqualPsnr.Point>> sweeps = new HashMap<>();
        for (int f : numbers) {
            step("frame " + f + ": full depth (the reference), then the rule at " + spec.contrasts().size()
                + " contrasts replayed from its samples");
            FullDepthStore store = new FullDepthStore();
            Rendered full = render(spec.frameJob(f, spec.image(), new PolicyChoice.Prepared(
                RenderSession.builtIn(Policies.FULL, null).addObserver(store)), Outputs.NONE));
            Path reference = spec.file("reference", f);
            ImageIo.writePng(full.image().toWrittenImage().toDisplayImage(), reference);
            // Measured against the PNG as written, as every job with --reference is.
            ImageBuffer referencePixels = ImageIo.readBuffer(reference);
            references.put(f, new Measured(full.render().wallTimeSeconds(), full.render().lass().gridSamplesPerPixel(),
                Double.NaN));
            List<EqualPsnr.Point> sweep = new ArrayList<>();
            for (float c : spec.contrasts()) {
                Rendered replay = render(spec.frameJob(f, spec.image().withContrast(c), new PolicyChoice.Prepared(
                    RenderSession.builtIn(Policies.CONTRAST, null).replayFrom(store)), Outputs.NONE));
                double psnr = ErrorMetrics.compare(replay.image().toWrittenImage(), referencePixels).psnr();
                sweep.add(new EqualPsnr.Point(c, psnr, replay.render().lass().gridSamplesPerPixel()));
            }
            sweeps.put(f, sweep);
        }

        step("lass --learn over " + (n == 1 ? "the image" : n + " frames") + " (the first learns, later frames reuse"
            + " its model; probe, patches, training and match included)");
        RenderJob learn = RenderJob.of(spec.scene()).withFrames(spec.frames()).withImage(spec.image())
            .withPolicy(new PolicyChoice.Learn(null, null, null))
            .withOutputs(new Outputs(spec.pattern("learned"), null, spec.pattern("reference"), null, null));
        List<Rendered> learned = learn.render(io, null, r -> { }, true);
        if (learned.size() != n) {
            throw new IllegalStateException("--learn rendered " + learned.size() + " of " + n + " frames");
        }

        // The rule for real, timed, at the contrasts that bracket each frame's lass PSNR.
        step("Sunflow's bucket sampler at the contrasts that bracket each frame's PSNR, timed");
        List<Frame> frames = new ArrayList<>();
        List<String> mismatches = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            int f = numbers.get(i);
            RenderResult lassResult = learned.get(i).render();
            Measured lass = Measured.of(lassResult);
            EqualPsnr.Bracket bracket = EqualPsnr.at(sweeps.get(f), lass.psnr()).orElse(null);
            Measured low = null;
            Measured high = null;
            if (bracket != null) {
                Map<Float, Measured> real = new HashMap<>();
                for (EqualPsnr.Point p : List.of(bracket.low(), bracket.high())) {
                    if (!real.containsKey(p.contrast())) {
                        Measured m = stock(f, p.contrast());
                        real.put(p.contrast(), m);
                        if (m.samplesPerPixel() != p.samplesPerPixel() || m.psnr() != p.psnr()) {
                            mismatches.add(String.format(Locale.ROOT, "frame %d contrast %s: rendered %.4f spp %.3f dB,"
                                + " replayed %.4f spp %.3f dB", f, p.contrast(), m.samplesPerPixel(), m.psnr(),
                                p.samplesPerPixel(), p.psnr()));
                        }
                    }
                }
                low = real.get(bracket.low().contrast());
                high = real.get(bracket.high().contrast());
            }
            frames.add(new Frame(f, references.get(f), lass, Learning.of(lassResult), sweeps.get(f), bracket, low, high));
        }
        return new Result(spec, frames, mismatches, (System.nanoTime() - start) / 1e9);
    }

    /** Sunflow's own bucket sampler at {@code contrast} on frame {@code f}, against that frame's reference. */
    private Measured stock(int f, float contrast) {
        ImageSettings stock = spec.image().withSampler(SunflowDefaults.SAMPLER).withContrast(contrast);
        return Measured.of(render(spec.frameJob(f, stock, new PolicyChoice.Stock(),
            Outputs.NONE.withReference(spec.file("reference", f)))).render());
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
