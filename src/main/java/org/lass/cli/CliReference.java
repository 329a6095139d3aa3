package org.lass.cli;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;

import org.lass.render.Io;

import picocli.CommandLine;

/**
 * Writes {@code docs/cli.md}, the flag reference, from picocli's own usage help of every command
 * (the text {@code lass COMMAND --help} prints), so the reference cannot drift from the code.
 * {@code CliReferenceTest} fails when the file in the repository is stale; regenerate it with
 * {@code mvn -B -q verify -Dtest=CliReferenceTest -Dlass.updateCliDoc=true}.
 */
public final class CliReference {
    /** Fixed width, so the text does not depend on the terminal that generates it. */
    static final int WIDTH = 100;

    private CliReference() {
    }

    /** The whole reference as Markdown. */
    public static String markdown() {
        PrintStream sink = new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8);
        CommandLine root = Main.commandLine(new Io(sink, sink));
        root.setUsageHelpWidth(WIDTH);
        root.setUsageHelpAutoWidth(false);
        StringBuilder md = new StringBuilder();
        md.append("# lass command-line reference\n\n");
        md.append("Generated from the commands' own `--help` by `org.lass.cli.CliReference`; do not edit by hand.\n");
        md.append("`CliReferenceTest` fails when this file is stale; regenerate it with\n");
        md.append("`mvn -B -q verify -Dtest=CliReferenceTest -Dlass.updateCliDoc=true`.\n\n");
        md.append("Commands:");
        for (String name : root.getSubcommands().keySet()) {
            md.append(" [`").append(name).append("`](#lass-").append(name).append(')');
        }
        md.append(".\n");
        section(md, "lass", root);
        for (var entry : root.getSubcommands().entrySet()) {
            section(md, "lass " + entry.getKey(), entry.getValue());
        }
        return md.toString();
    }

    private static void section(StringBuilder md, String title, CommandLine command) {
        StringWriter text = new StringWriter();
        command.usage(new PrintWriter(text), CommandLine.Help.Ansi.OFF);
        md.append("\n## ").append(title).append("\n\n```text\n");
        for (String line : text.toString().split("\\R", -1)) {
            md.append(line.stripTrailing()).append('\n');
        }
        while (md.length() > 1 && md.charAt(md.length() - 1) == '\n' && md.charAt(md.length() - 2) == '\n') {
            md.setLength(md.length() - 1);
        }
        md.append("```\n");
    }
}
