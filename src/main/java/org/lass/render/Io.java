package org.lass.render;

import java.io.PrintStream;

/** The streams a command writes to: results to {@code out}, errors, logs and progress to {@code err}. */
public record Io(PrintStream out, PrintStream err) {
}
