package org.lass.scene;

import java.io.PrintStream;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;

import me.tongfei.progressbar.ConsoleProgressBarConsumer;
import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressBarStyle;

import org.sunflow.system.UI;
import org.sunflow.system.UserInterface;

/**
 * The one Sunflow {@link UserInterface} lass installs. It forwards Sunflow's log lines to a
 * stream at the chosen verbosity, lets loaders and renderers {@link #capture() capture} the
 * errors and warnings Sunflow reports while they run, and shows task progress as a progress bar
 * when asked.
 *
 * <p>Verbosity follows Sunflow's levels: 0 nothing, 1 errors, 2 warnings, 3 information,
 * 4 details. Sunflow's own filter is opened fully so that captures see every error whatever the
 * printed level.
 */
public final class SunflowLog implements UserInterface {
    /** Default verbosity of lass: errors and warnings. */
    public static final int DEFAULT_VERBOSITY = 2;

    private static final SunflowLog INSTANCE = new SunflowLog();

    /** Copies of one error or warning printed per load or render; further copies are dropped. */
    static final int REPEATS_SHOWN = 3;

    private final List<Capture> captures = new CopyOnWriteArrayList<>();
    private final Map<String, Integer> printed = new ConcurrentHashMap<>();
    private volatile int verbosity = DEFAULT_VERBOSITY;
    private volatile PrintStream stream = System.err;
    private volatile boolean progressEnabled;
    private ProgressBar progressBar;
    private int progressMin;

    private SunflowLog() {
    }

    /** Installs the lass interface into Sunflow's {@code UI} (idempotent) and returns it. */
    public static synchronized SunflowLog install() {
        UI.set(INSTANCE);
        UI.verbosity(4);
        return INSTANCE;
    }

    /** Sets the verbosity (Sunflow's levels 0..4) of the printed lines. */
    public SunflowLog verbosity(int level) {
        if (level < 0 || level > 4) {
            throw new RenderOptionException("verbosity must be 0..4, got " + level);
        }
        this.verbosity = level;
        return this;
    }

    public int verbosity() {
        return verbosity;
    }

    /** Sets the stream log lines and the progress bar go to (standard error by default). */
    public SunflowLog stream(PrintStream target) {
        this.stream = target;
        return this;
    }

    public PrintStream stream() {
        return stream;
    }

    /** Turns the progress bar for Sunflow's tasks (rendering, photon passes...) on or off. */
    public SunflowLog progress(boolean enabled) {
        this.progressEnabled = enabled;
        return this;
    }

    /** Starts collecting the errors and warnings Sunflow reports until the capture is closed. */
    public static Capture capture() {
        install();
        Capture capture = new Capture();
        INSTANCE.printed.clear();
        INSTANCE.captures.add(capture);
        return capture;
    }

    @Override
    public void print(UI.Module module, UI.PrintLevel level, String message) {
        boolean captured = false;
        for (Capture capture : captures) {
            capture.add(level, module, message);
            captured = true;
        }
        // Errors seen by a capture become the loader's or renderer's exception message.
        if (captured && level == UI.PrintLevel.ERROR && verbosity < 4) {
            return;
        }
        if (level.ordinal() + 1 <= verbosity) {
            // Sunflow warns once per sample about NaN or infinite shading: show a few copies, not millions.
            int copies = level.ordinal() <= UI.PrintLevel.WARN.ordinal()
                    ? printed.merge(module + " " + message, 1, Integer::sum) : 1;
            if (copies <= REPEATS_SHOWN) {
                stream.println(UI.formatOutput(module, level, message)
                        + (copies == REPEATS_SHOWN ? " (repeated; further copies not shown)" : ""));
            }
        }
    }

    @Override
    public synchronized void taskStart(String name, int min, int max) {
        closeBar();
        if (!progressEnabled) {
            return;
        }
        progressMin = min;
        progressBar = new ProgressBarBuilder()
                .setTaskName(name)
                .setInitialMax(Math.max(1, max - min))
                .setStyle(ProgressBarStyle.ASCII)
                .setUpdateIntervalMillis(200)
                .setConsumer(new ConsoleProgressBarConsumer(stream))
                .build();
    }

    @Override
    public synchronized void taskUpdate(int current) {
        if (progressBar != null) {
            progressBar.stepTo(current - progressMin);
        }
    }

    @Override
    public synchronized void taskStop() {
        closeBar();
    }

    private void closeBar() {
        if (progressBar != null) {
            progressBar.close();
            progressBar = null;
        }
    }

    /** One line Sunflow reported while a capture was open. */
    public record Message(UI.PrintLevel level, UI.Module module, String text) {
    }

    /** Errors and warnings collected between {@link SunflowLog#capture()} and {@link #close()}. */
    public static final class Capture implements AutoCloseable {
        private final List<Message> messages = new ArrayList<>();
        private final Set<Message> seen = new HashSet<>();

        /** Keeps each distinct message once: a render can warn once per sample. */
        private synchronized void add(UI.PrintLevel level, UI.Module module, String text) {
            if (level == UI.PrintLevel.ERROR || level == UI.PrintLevel.WARN) {
                Message message = new Message(level, module, text);
                if (seen.add(message)) {
                    messages.add(message);
                }
            }
        }

        /** Every distinct error and warning captured so far, in order of first appearance. */
        public synchronized List<Message> messages() {
            return List.copyOf(messages);
        }

        /** The error lines captured so far. */
        public synchronized List<String> errors() {
            return messages.stream().filter(m -> m.level() == UI.PrintLevel.ERROR).map(Message::text).toList();
        }

        @Override
        public void close() {
            INSTANCE.captures.remove(this);
        }
    }
}
