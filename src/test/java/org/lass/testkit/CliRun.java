package org.lass.testkit;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.List;

import org.lass.cli.Main;

/**
 * One in-process run of the {@code lass} command line: its exit code and what it wrote to standard
 * output and standard error. The one CLI fixture of the tests.
 */
public record CliRun(int code, String out, String err) {
    /** Runs {@code lass ARGS} in this JVM ({@link Main#run}) with both streams captured. */
    public static CliRun of(String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int code = Main.run(args, new PrintStream(out, true, StandardCharsets.UTF_8),
            new PrintStream(err, true, StandardCharsets.UTF_8));
        return new CliRun(code, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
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
