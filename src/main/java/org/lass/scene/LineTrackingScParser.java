package org.lass.scene;

import java.util.List;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.sunflow.SunflowAPIInterface;
import org.sunflow.core.parser.SCParser;
import org.sunflow.system.UI;

/**
 * Sunflow's {@code .sc} parser with the checks it lacks: the line of a parse error, includes
 * and textures that do not exist, and the cost of the render. Sunflow only prints these (or
 * nothing) and goes on; this parser records each problem ({@link ParseProblems}), and
 * {@link SceneLoader} fails with them.
 *
 * <p>This class is the hook: it runs Sunflow's parse with the API checked ({@link CheckingApi}),
 * captures what Sunflow prints, and turns each problem into one naming the file and a line. The
 * line comes from Sunflow's private parser state ({@link ParserPosition}) or from the file's text
 * ({@link SceneFileLines}).
 */
public class LineTrackingScParser extends SCParser {
    private static final Pattern QUOTED = Pattern.compile("\"([^\"]+)\"");

    private final ParserPosition position = new ParserPosition(this);
    /** What Sunflow prints while this file is parsed, and how much of it has been turned into problems. */
    private SunflowLog.Capture capture;
    private int seenMessages;

    @Override
    public boolean parse(String filename, SunflowAPIInterface api) {
        // Sunflow's block loops wait for a "}" and do not stop at the end of the file. Once the parser has
        // called the API the line reader is lass's and stops them (EndOfFile); before that only this check can.
        int[] unclosed = SceneFileLines.unclosedBlocks(filename);
        if (unclosed[1] > 0) {
            ParseProblems.add(ParseProblems.where(filename, unclosed[1])
                    + ": this '{' is not closed before the end of the file");
            return false;
        }
        SunflowAPIInterface checked = CheckingApi.wrap(filename, api, position, () -> annotateMessages(filename, true));
        boolean ok;
        String failure = null;
        ParseProblems.addParsed(filename);
        IncludeStack.enter(filename);
        try (SunflowLog.Capture capture = SunflowLog.capture()) {
            this.capture = capture;
            try {
                ok = super.parse(filename, checked);
            } catch (NumberFormatException e) {
                ok = false;
                failure = "expected a number, found " + quoteNumberInput(e);
            } catch (ParserPosition.EndOfFile e) {
                ok = false;
                failure = unclosed[0] > 0 ? "the '{' of line " + unclosed[0] + " is not closed before the end of the file"
                        : e.getMessage();
            } catch (RuntimeException e) {
                ok = false;
                failure = e.toString();
            }
            annotateMessages(filename, false);
            if (!ok && (failure != null || capture.errors().isEmpty())) {
                // Errors Sunflow printed are problems already; an exception or a silent failure is not.
                ParseProblems.add(ParseProblems.where(filename, position.currentLine(filename, false)) + ": "
                        + (failure != null ? failure : "parse error"));
            }
        } finally {
            IncludeStack.leave();
            this.capture = null;
        }
        return ok;
    }

    /**
     * Whether a line Sunflow printed means the scene is broken: every error, and the warnings about
     * things it did not recognise or find (Sunflow goes on without them; lass does not).
     */
    static boolean isProblem(SunflowLog.Message message) {
        if (message.level() == UI.PrintLevel.ERROR) {
            return true;
        }
        String text = message.text().toLowerCase(Locale.ROOT);
        return message.level() == UI.PrintLevel.WARN
                && (text.startsWith("unrecognized") || text.contains("not declared") || text.startsWith("unable to"));
    }

    /**
     * Turns the problems Sunflow printed since the last call into problems naming this file and a
     * line: the last line up to the parser's that mentions the name the message quotes (or the token
     * it did not recognise), else the parser's line. An included file's parser, which runs first,
     * says the lines of its own messages.
     */
    private void annotateMessages(String filename, boolean parsing) {
        if (capture == null) {
            return;
        }
        List<SunflowLog.Message> messages = capture.messages();
        for (int i = seenMessages; i < messages.size(); i++) {
            SunflowLog.Message message = messages.get(i);
            String text = message.text();
            if (!isProblem(message) || !ParseProblems.explain(text)) {
                continue;
            }
            int line = position.currentLine(filename, parsing);
            Matcher quoted = QUOTED.matcher(text);
            if (quoted.find()) {
                line = SceneFileLines.lineWithToken(filename, quoted.group(1), line);
            } else if (text.startsWith("Unrecognized token ")) {
                line = SceneFileLines.lineWithToken(filename, text.substring("Unrecognized token ".length()).trim(), line);
            }
            ParseProblems.add(ParseProblems.where(filename, line) + ": " + text);
        }
        seenMessages = messages.size();
    }

    private static String quoteNumberInput(NumberFormatException e) {
        String message = String.valueOf(e.getMessage());
        int quote = message.indexOf('"');
        return quote >= 0 ? message.substring(quote) : message;
    }
}
