package org.lass.scene;

import java.io.IOException;
import java.nio.charset.Charset;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;

/**
 * Lines of a {@code .sc} file found from its text: the line naming a token or name (for a problem
 * Sunflow reports without a position), the line whose tokens are those Sunflow's parser holds, and
 * the blocks left open at the end of the file. Tokens are split as Sunflow's tokenizer splits them.
 * A file that cannot be read gives the fallback (the parser's own position, or 0).
 */
final class SceneFileLines {
    private SceneFileLines() {
    }

    /** The last line at or before {@code upTo} that mentions {@code name}, else {@code upTo}. */
    static int lineMentioning(String filename, String name, int upTo) {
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

    /** The last line up to {@code upTo} with {@code token} among its tokens, else {@link #lineMentioning}. */
    static int lineWithToken(String filename, String token, int upTo) {
        try {
            List<String> lines = Files.readAllLines(Path.of(filename), Charset.defaultCharset());
            int last = upTo > 0 ? Math.min(upTo, lines.size()) : lines.size();
            for (int i = last; i >= 1; i--) {
                if (tokens(lines.get(i - 1)).contains(token)) {
                    return i;
                }
            }
        } catch (IOException | RuntimeException e) {
            // fall through
        }
        return lineMentioning(filename, token, upTo);
    }

    /** The only line whose whitespace-separated tokens are {@code tokens}, else 0. */
    static int lineWithTokens(String filename, String[] tokens) {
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

    /**
     * Braces as Sunflow's tokenizer splits the file (whitespace outside double quotes, quotes dropped,
     * a token starting with '%' or '#' comments out the rest of the line): the line of the innermost
     * '{' still open at the end of the file, and the line of the file's first '{' when a '{' stays
     * open and no '}' follows that first one (then the first block runs to the end of the file, and
     * the parser may not call the API at all before it); 0 for none, or when the file cannot be read.
     */
    static int[] unclosedBlocks(String filename) {
        List<String> lines;
        try {
            lines = Files.readAllLines(Path.of(filename), Charset.defaultCharset());
        } catch (IOException | RuntimeException e) {
            return new int[] {0, 0}; // Sunflow reports it
        }
        Deque<Integer> open = new ArrayDeque<>();
        int first = 0;
        boolean closeAfterFirst = false;
        for (int i = 0; i < lines.size(); i++) {
            for (String token : tokens(lines.get(i))) {
                if (token.equals("{")) {
                    first = first == 0 ? i + 1 : first;
                    open.push(i + 1);
                } else if (token.equals("}")) {
                    closeAfterFirst |= first > 0;
                    if (!open.isEmpty()) {
                        open.pop();
                    }
                }
            }
        }
        return new int[] {open.isEmpty() ? 0 : open.peek(), !open.isEmpty() && !closeAfterFirst ? first : 0};
    }

    /** One line's tokens, split as {@code org.sunflow.system.Parser} splits them. */
    static List<String> tokens(String line) {
        List<String> tokens = new ArrayList<>();
        StringBuilder token = new StringBuilder();
        boolean quoted = false;
        for (int i = 0; i < line.length(); i++) {
            char c = line.charAt(i);
            if (token.length() == 0 && (c == '%' || c == '#')) {
                break;
            }
            boolean quote = c == '"';
            quoted ^= quote;
            if (!quote && (quoted || !Character.isWhitespace(c))) {
                token.append(c);
            } else if (token.length() > 0) {
                tokens.add(token.toString());
                token.setLength(0);
            }
        }
        if (token.length() > 0) {
            tokens.add(token.toString());
        }
        return tokens;
    }
}
