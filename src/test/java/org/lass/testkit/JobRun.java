package org.lass.testkit;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.function.Function;

import org.lass.metrics.ErrorReport;
import org.lass.render.Io;
import org.lass.render.RenderJob;
import org.lass.render.RenderResult;
import org.lass.render.Rendered;
import org.lass.render.SparkResult;
import org.lass.render.UsageException;

/**
 * One typed render in this JVM: a {@link RenderJob} run through the real job runner
 * ({@link RenderJob#render}), what it wrote to its two streams captured, and its frames kept
 * (pixels, typed results, a learned model). The one fixture of the tests of render, sampling,
 * training and the other packages below the front ends; the command line's own fixture is
 * {@code cli.CliRun}. Read figures from {@link #result}: nothing here parses text.
 *
 * @param frames what each frame rendered, in order (empty with {@code buildOnly})
 * @param results the typed result of each frame (for {@link #capture}d front ends, the only part)
 * @param out what the run wrote to standard output (a job prints no summary: that is the front end's)
 * @param err logs, warnings and the store's lines
 */
public record JobRun(List<Rendered> frames, List<RenderResult> results, String out, String err) {
    public JobRun {
        frames = List.copyOf(frames);
        results = List.copyOf(results);
    }

    /** Renders {@code job}; a bad value is the {@link UsageException} the job throws (see {@link #usageError}). */
    public static JobRun of(RenderJob job) {
        Captured streams = new Captured();
        List<Rendered> frames = job.render(streams.io, null, r -> { }, true);
        return new JobRun(frames, frames.stream().map(Rendered::render).toList(), streams.out(), streams.err());
    }

    /**
     * Runs a typed front end's entry point that returns results (e.g. {@code SparkCommand.run(job, master,
     * io)}) with both streams captured; no frames, only its results.
     */
    public static JobRun capture(Function<Io, List<RenderResult>> run) {
        Captured streams = new Captured();
        List<RenderResult> results = run.apply(streams.io);
        return new JobRun(List.of(), results, streams.out(), streams.err());
    }

    /**
     * How a typed front end's entry point (as for {@link #capture}) refuses its input, as the command
     * line will report it; fails when it succeeds, or when a stack trace was printed on the way.
     */
    public static Failure failure(Function<Io, ?> run) {
        Captured streams = new Captured();
        Failure failure = Failure.of(() -> run.apply(streams.io));
        String printed = streams.out() + streams.err();
        assertFalse(printed.contains("\tat ") || printed.contains("Exception in thread"), "stack trace:\n" + printed);
        return failure;
    }

    /** The message of the {@link UsageException} {@code job} fails with (fails when it renders). */
    public static String usageError(RenderJob job) {
        return assertThrows(UsageException.class, () -> of(job), "a usage error expected").getMessage();
    }

    /** The result of a one-frame render (of an animation, its last frame); fails when there is none. */
    public RenderResult result() {
        assertFalse(results.isEmpty(), "no render result:\n" + err);
        return results.get(results.size() - 1);
    }

    /** What the one-frame render (of an animation, its last frame) rendered: pixels, stats, model. */
    public Rendered frame() {
        assertFalse(frames.isEmpty(), "no frame rendered:\n" + err);
        return frames.get(frames.size() - 1);
    }

    /** lass's session of {@link #result} (fails for Sunflow's own sampler). */
    public RenderResult.Session session() {
        RenderResult.Session session = result().lass();
        assertNotNull(session, "not a lass render: " + result());
        return session;
    }

    /** The error against the reference of {@link #result} (fails without a reference). */
    public ErrorReport error() {
        RenderResult.Reference reference = result().reference();
        assertNotNull(reference, "no reference: " + result());
        return reference.error();
    }

    /** The Spark part of {@link #result} (fails for a local render). */
    public SparkResult spark() {
        SparkResult spark = result().spark();
        assertNotNull(spark, "not a Spark render: " + result());
        return spark;
    }

    /**
     * Asserts that this render took fewer than {@code maxShare} of {@code full}'s grid samples per
     * pixel and reached more than {@code minPsnr} against its reference; prints what it measured.
     */
    public void assertFewerSamplesAtPsnr(String what, JobRun full, double maxShare, double minPsnr) {
        double samples = session().gridSamplesPerPixel();
        double fullSamples = full.session().gridSamplesPerPixel();
        double psnr = error().psnr();
        System.out.println(what + " measured: " + samples + " of " + fullSamples + " samples/px at " + psnr + " dB");
        assertTrue(samples < maxShare * fullSamples, what + ": " + samples + " vs " + fullSamples + " samples/px");
        assertTrue(psnr > minPsnr, what + ": PSNR " + psnr);
    }

    /** The non-blank lines of standard error. */
    public List<String> errLines() {
        return err.lines().filter(l -> !l.isBlank()).toList();
    }

    /** Two captured UTF-8 streams. */
    private static final class Captured {
        final ByteArrayOutputStream out = new ByteArrayOutputStream();
        final ByteArrayOutputStream err = new ByteArrayOutputStream();
        final Io io = new Io(new PrintStream(out, true, StandardCharsets.UTF_8),
            new PrintStream(err, true, StandardCharsets.UTF_8));

        String out() {
            io.out().flush();
            return out.toString(StandardCharsets.UTF_8);
        }

        String err() {
            io.err().flush();
            return err.toString(StandardCharsets.UTF_8);
        }
    }
}
