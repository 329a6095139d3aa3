package org.lass.scene;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;

/**
 * The {@code .sc} files being parsed on this thread, outermost first, each with the line of the
 * include it is in: an include of a file already on the stack (a cycle) or one level deeper than
 * {@link #MAX_INCLUDE_DEPTH} is refused with the chain of includes that led to it.
 */
final class IncludeStack {
    /** Deepest nesting of included files; deeper is an error, as is a file that includes itself. */
    static final int MAX_INCLUDE_DEPTH = 64;

    private static final ThreadLocal<Deque<Frame>> INCLUDES = ThreadLocal.withInitial(ArrayDeque::new);

    private IncludeStack() {
    }

    /** A file being parsed and the line of the include it is in (0 while none). */
    private static final class Frame {
        final String file;
        final Path key;
        int includeLine;

        Frame(String file) {
            this.file = file;
            this.key = canonical(file);
        }
    }

    /** The parse of {@code file} starts on this thread. */
    static void enter(String file) {
        INCLUDES.get().addLast(new Frame(file));
    }

    /** The innermost parse on this thread ends. */
    static void leave() {
        INCLUDES.get().removeLast();
    }

    /**
     * The problem with including {@code resolved} from the innermost file at {@code line}: a cycle
     * (the file is already being parsed) or nesting deeper than {@link #MAX_INCLUDE_DEPTH}; else null.
     */
    static String includeProblem(String resolved, int line) {
        Deque<Frame> includes = INCLUDES.get();
        includes.peekLast().includeLine = line;
        Path key = canonical(resolved);
        boolean cycle = includes.stream().anyMatch(f -> f.key.equals(key));
        if (!cycle && includes.size() < MAX_INCLUDE_DEPTH) {
            return null;
        }
        List<String> chain = new ArrayList<>();
        boolean started = !cycle;
        for (Frame frame : includes) {
            started |= frame.key.equals(key);
            if (started) {
                chain.add(Path.of(frame.file).getFileName() + ", line " + frame.includeLine);
            }
        }
        chain.add(Path.of(resolved).getFileName().toString());
        if (chain.size() > 8) {
            int hidden = chain.size() - 6;
            List<String> shortened = new ArrayList<>(chain.subList(0, 3));
            shortened.add("(" + hidden + " more)");
            shortened.addAll(chain.subList(chain.size() - 3, chain.size()));
            chain = shortened;
        }
        return (cycle ? "include cycle: " : "includes nested deeper than " + MAX_INCLUDE_DEPTH + " files: ")
                + String.join(" -> ", chain);
    }

    private static Path canonical(String file) {
        Path path = Path.of(file).toAbsolutePath().normalize();
        try {
            return path.toRealPath();
        } catch (IOException | RuntimeException e) {
            return path;
        }
    }
}
