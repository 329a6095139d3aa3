package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.List;

import org.lass.metrics.ErrorReport;
import org.lass.render.RenderResult;
import org.lass.render.SparkResult;

/**
 * One in-process run of the {@code lass} command line: its exit code, what it wrote to standard
 * output and standard error and, for {@code lass render}, the typed results it printed. The one CLI
 * fixture of the tests: read figures from {@link #result}, not from the printed summary.
 */
public record CliRun(int code, String out, String err, List<RenderResult> results) {
    public CliRun {
        results = List.copyOf(results);
    }

    public CliRun(int code, String out, String err) {
        this(code, out, err, List.of());
    }

    /**
     * Runs {@code lass ARGS} in this JVM with both streams captured: {@link Main#run}, or for
     * {@code render} {@link Main#render} and for {@code spark} {@link Main#spark}, which also keep the
     * results.
     */
    public static CliRun of(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        PrintStream outStream = new PrintStream(out, true, StandardCharsets.UTF_8);
        PrintStream errStream = new PrintStream(err, true, StandardCharsets.UTF_8);
        int code;
        List<RenderResult> results = List.of();
        if (args.length > 0 && (args[0].equals("render") || args[0].equals("spark"))) {
            String[] commandArgs = Arrays.copyOfRange(args, 1, args.length);
            Main.CommandResults rendered = args[0].equals("render") ? Main.render(commandArgs, outStream, errStream)
                : Main.spark(commandArgs, outStream, errStream);
            code = rendered.code();
            results = rendered.results();
        } else {
            code = Main.run(args, outStream, errStream);
        }
        return new CliRun(code, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8), results);
    }

    /** The result of a one-frame render (of an animation, its last frame); fails when there is none. */
    public RenderResult result() {
        assertFalse(results.isEmpty(), "no render result (exit " + code + "):\n" + err);
        return results.get(results.size() - 1);
    }

    /** The Spark part of {@link #result} (fails for a local render). */
    public SparkResult spark() {
        SparkResult spark = result().spark();
        assertNotNull(spark, "not a lass spark render:\n" + out);
        return spark;
    }

    /** lass's session of {@link #result} (fails for Sunflow's own sampler). */
    public RenderResult.Session session() {
        RenderResult.Session session = result().lass();
        assertNotNull(session, "not a lass render:\n" + out);
        return session;
    }

    /** The error against the reference of {@link #result} (fails without a reference). */
    public ErrorReport error() {
        RenderResult.Reference reference = result().reference();
        assertNotNull(reference, "no reference:\n" + out);
        return reference.error();
    }

    /** The non-blank lines of standard error. */
    public List<String> errLines() {
        return err.lines().filter(l -> !l.isBlank()).toList();
    }

    /** The command's one error line (fails unless there is exactly one, without a stack trace). */
    public String errorLine() {
        List<String> lines = errLines();
        assertEquals(1, lines.size(), "one error line expected:\n" + err);
        assertTrue(lines.get(0).startsWith("lass: error: "), lines.get(0));
        assertFalse(err.contains("\tat "), "stack trace:\n" + err);
        return lines.get(0);
    }

    /** Fails unless the exit code is 0; returns this run. */
    public CliRun ok() {
        assertEquals(0, code, err);
        return this;
    }
}
