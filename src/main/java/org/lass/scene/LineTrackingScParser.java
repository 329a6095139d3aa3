package org.lass.scene;

import java.io.BufferedReader;
import java.io.IOException;
import java.lang.reflect.Field;
import java.lang.reflect.InvocationHandler;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.lang.reflect.Proxy;
import java.nio.charset.Charset;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

import org.sunflow.SunflowAPI;
import org.sunflow.SunflowAPIInterface;
import org.sunflow.core.parser.SCParser;
import org.sunflow.system.Parser;

/**
 * Sunflow's {@code .sc} parser with the checks it lacks: the line of a parse error, includes
 * and textures that do not exist. Sunflow only prints these (or nothing) and goes on; this
 * parser records each problem, and {@link SceneLoader} fails with them.
 *
 * <p>The position comes from Sunflow's private parser state (read by reflection): the number of
 * characters its line reader has not consumed yet tells which line it was reading.
 */
public class LineTrackingScParser extends SCParser {
    private static final ThreadLocal<List<String>> PROBLEMS = ThreadLocal.withInitial(ArrayList::new);

    /** Problems recorded on this thread since the last call, cleared by the call. */
    static List<String> takeProblems() {
        List<String> problems = new ArrayList<>(PROBLEMS.get());
        PROBLEMS.get().clear();
        return problems;
    }

    private CountingReader counter;
    private boolean countingFailed;

    @Override
    public boolean parse(String filename, SunflowAPIInterface api) {
        SunflowAPIInterface checked = checkingProxy(filename, api);
        boolean ok;
        String failure = null;
        try (SunflowLog.Capture capture = SunflowLog.capture()) {
            try {
                ok = super.parse(filename, checked);
            } catch (NumberFormatException e) {
                ok = false;
                failure = "expected a number, found " + quoteNumberInput(e);
            } catch (RuntimeException e) {
                ok = false;
                failure = e.toString();
            }
            if (!ok) {
                if (failure == null) {
                    List<String> errors = capture.errors();
                    failure = errors.isEmpty() ? "parse error" : errors.get(errors.size() - 1);
                }
                int line = currentLine(filename, false);
                PROBLEMS.get().add(where(filename, line) + ": " + failure);
            }
        }
        return ok;
    }

    private static String quoteNumberInput(NumberFormatException e) {
        String message = String.valueOf(e.getMessage());
        int quote = message.indexOf('"');
        return quote >= 0 ? message.substring(quote) : message;
    }

    private static String where(String filename, int line) {
        return line > 0 ? filename + ", line " + line : filename;
    }

    /** Wraps the API so that includes and textures are checked before Sunflow sees them. */
    private SunflowAPIInterface checkingProxy(String filename, SunflowAPIInterface api) {
        if (!(api instanceof SunflowAPI real)) {
            return api;
        }
        InvocationHandler handler = (proxy, method, args) -> {
            startCounting(filename);
            if (method.getName().equals("include") && args != null && args.length == 1) {
                String name = String.valueOf(args[0]);
                if (!Files.isRegularFile(Path.of(real.resolveIncludeFilename(name)))) {
                    PROBLEMS.get().add(where(filename, lineMentioning(filename, name, currentLine(filename, true)))
                            + ": included file \"" + name + "\" not found");
                    return Boolean.FALSE;
                }
            } else if (isTextureParameter(method, args)) {
                String name = String.valueOf(args[1]);
                if (!Files.isRegularFile(Path.of(real.resolveTextureFilename(name)))) {
                    PROBLEMS.get().add(where(filename, lineMentioning(filename, name, currentLine(filename, true)))
                            + ": texture \"" + name + "\" not found");
                }
            }
            return invoke(method, real, args);
        };
        return (SunflowAPIInterface) Proxy.newProxyInstance(SunflowAPIInterface.class.getClassLoader(),
                new Class<?>[] {SunflowAPIInterface.class}, handler);
    }

    private static boolean isTextureParameter(Method method, Object[] args) {
        return method.getName().equals("parameter") && args != null && args.length == 2
                && args[1] instanceof String && "texture".equals(args[0]);
    }

    private static Object invoke(Method method, Object target, Object[] args) throws Throwable {
        try {
            return method.invoke(target, args);
        } catch (InvocationTargetException e) {
            throw e.getCause();
        }
    }

    /** The last line at or before {@code upTo} that mentions {@code name}, else {@code upTo}. */
    private static int lineMentioning(String filename, String name, int upTo) {
        try {
            List<String> lines = Files.readAllLines(Path.of(filename), Charset.defaultCharset());
            int last = upTo > 0 ? Math.min(upTo, lines.size()) : lines.size();
            for (int i = last; i >= 1; i--) {
                if (lines.get(i - 1).contains(name)) {
                    return i;
                }
            }
        } catch (IOException | RuntimeException e) {
            // fall through to the parser's own position
        }
        return upTo;
    }

    /**
     * From the first API call on, Sunflow's line reader is wrapped in one that counts lines, so
     * the position is known even after Sunflow closes its parser on an error.
     */
    private void startCounting(String filename) {
        if (counter != null || countingFailed) {
            return;
        }
        try {
            Object parser = parserField().get(this);
            Field readerField = readerField();
            BufferedReader reader = parser == null ? null : (BufferedReader) readerField.get(parser);
            if (reader == null) {
                return;
            }
            int line = lineFromRemaining(filename, reader, true);
            if (line <= 0) {
                countingFailed = true;
                return;
            }
            counter = new CountingReader(reader, line);
            readerField.set(parser, counter);
        } catch (ReflectiveOperationException | RuntimeException e) {
            countingFailed = true;
        }
    }

    /** The 1-based line Sunflow's parser is reading, or 0 when it cannot be told. */
    private int currentLine(String filename, boolean keepReader) {
        if (counter != null) {
            return counter.line();
        }
        try {
            Object parser = parserField().get(this);
            if (parser == null) {
                return 0;
            }
            BufferedReader reader = (BufferedReader) readerField().get(parser);
            if (reader != null) {
                return lineFromRemaining(filename, reader, keepReader);
            }
            Field tokensField = Parser.class.getDeclaredField("lineTokens");
            tokensField.setAccessible(true);
            return lineWithTokens(filename, (String[]) tokensField.get(parser));
        } catch (ReflectiveOperationException | RuntimeException e) {
            return 0;
        }
    }

    private static Field parserField() throws NoSuchFieldException {
        Field field = SCParser.class.getDeclaredField("p");
        field.setAccessible(true);
        return field;
    }

    private static Field readerField() throws NoSuchFieldException {
        Field field = Parser.class.getDeclaredField("bf");
        field.setAccessible(true);
        return field;
    }

    /** The line a reader is on: the characters it has not handed out yet tell. */
    private static int lineFromRemaining(String filename, BufferedReader reader, boolean keepReader) {
        try {
            String text = Files.readString(Path.of(filename), Charset.defaultCharset());
            if (keepReader) {
                reader.mark(text.length() + 1);
            }
            long remaining = 0;
            char[] buffer = new char[8192];
            for (int n; (n = reader.read(buffer)) > 0; ) {
                remaining += n;
            }
            if (keepReader) {
                reader.reset();
            }
            int consumed = (int) Math.max(0, Math.min(text.length(), text.length() - remaining));
            int line = 0;
            for (int i = 0; i < consumed; i++) {
                if (text.charAt(i) == '\n') {
                    line++;
                }
            }
            if (consumed == 0 || text.charAt(consumed - 1) != '\n') {
                line++;
            }
            return line;
        } catch (IOException | RuntimeException e) {
            return 0;
        }
    }

    /** The only line whose whitespace-separated tokens are {@code tokens}, else 0. */
    private static int lineWithTokens(String filename, String[] tokens) {
        if (tokens == null || tokens.length == 0) {
            return 0;
        }
        try {
            List<String> lines = Files.readAllLines(Path.of(filename), Charset.defaultCharset());
            String wanted = String.join(" ", tokens).replace("\"", "");
            int found = 0;
            for (int i = 0; i < lines.size(); i++) {
                String line = lines.get(i).trim().replaceAll("\\s+", " ").replace("\"", "");
                if (line.equals(wanted)) {
                    if (found != 0) {
                        return 0;
                    }
                    found = i + 1;
                }
            }
            return found;
        } catch (IOException | RuntimeException e) {
            return 0;
        }
    }

    /** A line reader that knows which line it handed out last. */
    private static final class CountingReader extends BufferedReader {
        private int line;

        CountingReader(BufferedReader in, int currentLine) {
            super(in);
            this.line = currentLine;
        }

        @Override
        public String readLine() throws IOException {
            String text = super.readLine();
            if (text != null) {
                line++;
            }
            return text;
        }

        int line() {
            return line;
        }
    }
}
