package org.lass.testkit;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.function.Executable;
import org.lass.render.UsageException;
import org.lass.scene.RenderOptionException;

/**
 * How a typed call (a job, the trainer, a loader) refused its input, in the terms the command line
 * reports it: a {@link Kind#USAGE} error ({@link UsageException} or {@link RenderOptionException}:
 * {@code cli.Main} exits 2) or a {@link Kind#FAILURE} (any other exception, an out-of-memory or
 * stack-overflow error: exit 1), and its message, which must be one line. The typed tests of bad
 * input assert this; the command line's test ({@code cli.MainTest}) holds {@code Main} to the same
 * mapping, so that the two cannot drift apart.
 *
 * @param kind usage error or failure
 * @param type the exception's class, for tallies and messages
 * @param message the one-line message the command line prints after {@code lass: error: }
 */
public record Failure(Kind kind, Class<? extends Throwable> type, String message) {
    /** The two ways a command fails, by exit code. */
    public enum Kind {
        /** A bad flag or value: exit 2. */
        USAGE(2),
        /** Bad input found while working (a file, a model, the memory): exit 1. */
        FAILURE(1);

        private final int exitCode;

        Kind(int exitCode) {
            this.exitCode = exitCode;
        }

        /** The exit code {@code cli.Main} ends with for this kind. */
        public int exitCode() {
            return exitCode;
        }
    }

    /**
     * What {@code thrown} tells the user; fails unless it is an exception or an out-of-memory or
     * stack-overflow error (any other {@link Error} escapes the command line) with a one-line,
     * non-blank message.
     */
    public static Failure of(Throwable thrown) {
        assertNotNull(thrown, "nothing thrown");
        assertTrue(thrown instanceof Exception || thrown instanceof OutOfMemoryError
            || thrown instanceof StackOverflowError, () -> "not an exception the command line reports: " + thrown);
        Kind kind = thrown instanceof UsageException || thrown instanceof RenderOptionException ? Kind.USAGE
            : Kind.FAILURE;
        String message = thrown.getMessage();
        if (thrown instanceof VirtualMachineError) {
            // The command line writes its own line for these (Main.fatalMessage), whatever the message.
            return new Failure(kind, thrown.getClass(), message == null ? thrown.toString() : message);
        }
        assertTrue(message != null && !message.isBlank(), () -> "no message: " + thrown);
        assertFalse(message.contains("\n") || message.contains("\r"), () -> "more than one line: " + message);
        return new Failure(kind, thrown.getClass(), message);
    }

    /** How {@code call} fails (fails when it does not). */
    public static Failure of(Executable call) {
        return of(assertThrows(Throwable.class, call, "bad input accepted"));
    }

    /** Fails unless this is of {@code expected} kind and its message contains every fragment; returns this. */
    public Failure expect(Kind expected, String... fragments) {
        assertTrue(kind == expected, () -> "a " + expected + " expected, got " + this);
        for (String fragment : fragments) {
            assertTrue(message.contains(fragment), () -> "'" + fragment + "' in: " + message);
        }
        return this;
    }
}
