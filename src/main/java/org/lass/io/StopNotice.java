package org.lass.io;

import java.io.PrintStream;

/**
 * One line on standard error when the JVM is stopped (Ctrl-C, {@code kill}) while a command runs,
 * saying what was being done and what is complete: {@code lass: interrupted: frame 7 of 0..9 stopped
 * (not written); frames 0..6 are complete}. The line is kept current with {@link #set}; closing the
 * notice (the command ended on its own) removes it. The temporary files of the write in progress
 * are deleted by {@link AtomicFile}'s own hook.
 */
public final class StopNotice implements AutoCloseable {
    private final Thread hook;
    private volatile String message;

    private StopNotice(PrintStream err, String message) {
        this.message = message;
        this.hook = new Thread(() -> {
            err.println("lass: interrupted: " + this.message);
            err.flush();
        }, "lass-stop-notice");
    }

    /** Installs a notice that prints {@code message} (as later {@link #set}) if the JVM stops. */
    public static StopNotice install(PrintStream err, String message) {
        StopNotice notice = new StopNotice(err, message);
        Runtime.getRuntime().addShutdownHook(notice.hook);
        return notice;
    }

    /** What the line says from now on. */
    public void set(String text) {
        this.message = text;
    }

    @Override
    public void close() {
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (IllegalStateException e) {
            // the JVM is stopping: the hook runs or ran
        }
    }
}
