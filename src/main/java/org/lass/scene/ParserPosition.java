package org.lass.scene;

import java.io.BufferedReader;
import java.io.IOException;
import java.lang.reflect.Field;
import java.nio.charset.Charset;
import java.nio.file.Files;
import java.nio.file.Path;

import org.sunflow.core.parser.SCParser;
import org.sunflow.system.Parser;

/**
 * The line one Sunflow {@code .sc} parser is reading, from its private state (read by reflection):
 * the number of characters its line reader has not handed out yet tells which line it was on. From
 * the first API call on, the reader is wrapped in one that counts lines, so the position is known
 * even after Sunflow closes its parser on an error, and that stops a block loop running past the end
 * of the file ({@link EndOfFile}).
 */
final class ParserPosition {
    private final SCParser parser;
    private CountingReader counter;
    private boolean countingFailed;

    /** The position of {@code parser}, which must be the parser whose file is asked about. */
    ParserPosition(SCParser parser) {
        this.parser = parser;
    }

    /** Wraps Sunflow's line reader in a counting one, once; nothing when it cannot be done. */
    void startCounting(String filename) {
        if (counter != null || countingFailed) {
            return;
        }
        try {
            Object tokenizer = parserField().get(parser);
            Field readerField = readerField();
            BufferedReader reader = tokenizer == null ? null : (BufferedReader) readerField.get(tokenizer);
            if (reader == null) {
                return;
            }
            int line = lineFromRemaining(filename, reader, true);
            if (line <= 0) {
                countingFailed = true;
                return;
            }
            counter = new CountingReader(reader, line);
            readerField.set(tokenizer, counter);
        } catch (ReflectiveOperationException | RuntimeException e) {
            countingFailed = true;
        }
    }

    /**
     * The 1-based line Sunflow's parser is reading, or 0 when it cannot be told. Without the counting
     * reader the remaining characters are read out, and put back when {@code keepReader} (the parse
     * goes on).
     */
    int currentLine(String filename, boolean keepReader) {
        if (counter != null) {
            return counter.line();
        }
        try {
            Object tokenizer = parserField().get(parser);
            if (tokenizer == null) {
                return 0;
            }
            BufferedReader reader = (BufferedReader) readerField().get(tokenizer);
            if (reader != null) {
                return lineFromRemaining(filename, reader, keepReader);
            }
            Field tokensField = Parser.class.getDeclaredField("lineTokens");
            tokensField.setAccessible(true);
            return SceneFileLines.lineWithTokens(filename, (String[]) tokensField.get(tokenizer));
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

    /** Sunflow's parser kept reading after the end of the file (a block loop that cannot end). */
    static final class EndOfFile extends RuntimeException {
        EndOfFile() {
            super("the file ends inside a block (a '}' is missing, or a value took its place)");
        }
    }

    /** A line reader that knows which line it handed out last, and stops a parser looping at the end. */
    private static final class CountingReader extends BufferedReader {
        /** Reads past the end a parse may make; Sunflow's own loops make one or two. */
        private static final int READS_PAST_END = 1000;
        private int line;
        private int pastEnd;

        CountingReader(BufferedReader in, int currentLine) {
            super(in);
            this.line = currentLine;
        }

        @Override
        public String readLine() throws IOException {
            String text = super.readLine();
            if (text != null) {
                line++;
            } else if (++pastEnd > READS_PAST_END) {
                throw new EndOfFile();
            }
            return text;
        }

        int line() {
            return line;
        }
    }
}
