package org.lass.cli;

import java.io.PrintStream;
import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;

import org.lass.render.Io;
import org.lass.render.RenderJob;
import org.lass.render.RenderResult;

import org.lass.render.UsageException;
import org.lass.scene.RenderOptionException;
import org.lass.scene.SunflowLog;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/**
 * The {@code lass} command line. {@link #run} does the work and returns the exit code (0 ok,
 * 1 failure, 2 usage error) so tests can call it in-process; {@link #main} only exits with it.
 * Errors are one line, {@code lass: error: ...}; a stack trace follows only with
 * {@code -v 4} or {@code LASS_DEBUG=1}.
 */
public final class Main {
    /** Exit code of a failed command. */
    public static final int EXIT_FAILURE = 1;
    /** Exit code of a usage error (bad flag or value). */
    public static final int EXIT_USAGE = 2;

    /** Weka's linear-algebra library logs a warning per missing native back end; lass does not use them. */
    private static final java.util.logging.Logger NETLIB_LOG = java.util.logging.Logger.getLogger("com.github.fommil");

    static {
        NETLIB_LOG.setLevel(java.util.logging.Level.OFF);
    }

    private Main() {
    }

    public static void main(String[] args) {
        System.exit(run(args, System.out, System.err));
    }

    /** Runs lass with {@code args}, writing to {@code out} and {@code err}; returns the exit code. */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        int code;
        try {
            CommandLine commandLine = commandLine(new Io(out, err));
            code = commandLine.execute(args);
        } catch (VirtualMachineError e) {
            code = fatal(e, err);
        }
        out.flush();
        err.flush();
        return code;
    }

    /**
     * {@code lass render ARGS} in-process, as {@link #run} runs it (same output, errors and exit
     * code), with the results it printed: one per frame, in order (none when it failed first).
     */
    public static CommandResults render(String[] renderArgs, PrintStream out, PrintStream err) {
        return keepingResults("render", renderArgs, out, err);
    }

    /** {@code lass spark ARGS} in-process, as {@link #render} runs {@code lass render}: the results it printed. */
    public static CommandResults spark(String[] sparkArgs, PrintStream out, PrintStream err) {
        return keepingResults("spark", sparkArgs, out, err);
    }

    private static CommandResults keepingResults(String command, String[] commandArgs, PrintStream out, PrintStream err) {
        List<RenderResult> results = new ArrayList<>();
        Io io = new Io(out, err);
        int code;
        try {
            String[] args = new String[commandArgs.length + 1];
            args[0] = command;
            System.arraycopy(commandArgs, 0, args, 1, commandArgs.length);
            // Only the command named runs, so both may hand their results to the same list.
            code = commandLine(io, new RenderCommand(io).onPrinted(results::add), results::add).execute(args);
        } catch (VirtualMachineError e) {
            code = fatal(e, err);
        }
        out.flush();
        err.flush();
        return new CommandResults(code, List.copyOf(results));
    }

    /** What {@link #render} and {@link #spark} return: the exit code and the results printed. */
    public record CommandResults(int code, List<RenderResult> results) {
    }

    /**
     * An {@link OutOfMemoryError} or {@link StackOverflowError} wherever it was thrown: one line and
     * exit 1, the stack trace only when debugging. What held the memory is unreachable by now.
     */
    static int fatal(VirtualMachineError e, PrintStream err) {
        err.println("lass: error: " + fatalMessage(e));
        if (debugWanted()) {
            e.printStackTrace(err);
        }
        return EXIT_FAILURE;
    }

    static String fatalMessage(VirtualMachineError e) {
        if (e instanceof OutOfMemoryError) {
            return "out of memory (" + oneLine(messageOf(e)) + ", heap " + org.lass.scene.RenderBudget.heapText()
                + "): render smaller or give Java more memory, e.g. LASS_JAVA_OPTS=-Xmx"
                + org.lass.scene.RenderBudget.suggestedHeap(2 * Runtime.getRuntime().maxMemory());
        }
        if (e instanceof StackOverflowError) {
            return "stack overflow: something nests too deeply for the stack (a scene script, a model, data);"
                + " LASS_DEBUG=1 shows where, LASS_JAVA_OPTS=-Xss64m gives a larger stack";
        }
        return oneLine(messageOf(e));
    }

    /** The command tree with its error handling; subcommands are registered here, in one place. */
    static CommandLine commandLine(Io io) {
        return commandLine(io, new RenderCommand(io));
    }

    private static CommandLine commandLine(Io io, RenderCommand render) {
        return commandLine(io, render, null);
    }

    /** The command tree; {@code sparkPrinted} (null: none) sees every result {@code lass spark} prints. */
    private static CommandLine commandLine(Io io, RenderCommand render, Consumer<RenderResult> sparkPrinted) {
        CommandLine root = new CommandLine(new LassCommand());
        root.addSubcommand("render", render);
        root.addSubcommand("demo", new DemoCommand(io));
        root.addSubcommand("bench", new BenchCommand(io));
        root.addSubcommand("preview", new org.lass.gui.PreviewCommand(io.err()));
        root.addSubcommand("train", new TrainCommand(io));
        root.addSubcommand("spark", sparkCommandLine(io, sparkPrinted));
        root.setPosixClusteredShortOptionsAllowed(false);
        root.setOut(new PrintWriter(io.out(), true));
        root.setErr(new PrintWriter(io.err(), true));
        root.setParameterExceptionHandler((e, args) -> {
            // picocli starts some messages (exclusive groups) with its own "Error: ".
            io.err().println("lass: error: " + oneLine(e.getMessage()).replaceFirst("^Error: ", "")
                    + " (see: lass " + subcommandName(e.getCommandLine()) + "--help)");
            return EXIT_USAGE;
        });
        root.setExecutionExceptionHandler((e, commandLine, parseResult) -> {
            VirtualMachineError fatal = fatalCause(e);
            if (fatal != null) {
                return fatal(fatal, io.err());
            }
            io.err().println("lass: error: " + oneLine(messageOf(e)));
            if (debugWanted()) {
                e.printStackTrace(io.err());
            }
            return e instanceof RenderOptionException || e instanceof UsageException ? EXIT_USAGE : EXIT_FAILURE;
        });
        return root;
    }

    /**
     * {@code lass spark}'s command line: its own flags and lass render's, parsed together once; the
     * render flags become the job when the command runs.
     */
    private static CommandLine sparkCommandLine(Io io, Consumer<RenderResult> printed) {
        RenderCommand.SparkFlags flags = new RenderCommand.SparkFlags();
        org.lass.spark.SparkCommand spark = new org.lass.spark.SparkCommand(io, flags::job);
        if (printed != null) {
            spark.onPrinted(printed);
        }
        return org.lass.spark.SparkCommand.commandLine(spark, flags.render, flags.lass);
    }

    /**
     * {@code SCENE [render flags]} of {@code lass spark} as the job they ask for, parsed as the command
     * parses them; a bad flag is a {@link UsageException} naming it. For callers that hold flags as text.
     */
    public static RenderJob sparkJob(List<String> args) {
        RenderCommand.SparkFlags flags = new RenderCommand.SparkFlags();
        CommandLine commandLine = new CommandLine(flags);
        commandLine.setPosixClusteredShortOptionsAllowed(false);
        try {
            commandLine.parseArgs(args.toArray(String[]::new));
        } catch (CommandLine.ParameterException e) {
            throw new UsageException(e.getMessage());
        }
        return flags.job();
    }

    /** An out-of-memory or stack-overflow error in the exception's causes, or null. */
    static VirtualMachineError fatalCause(Throwable e) {
        for (Throwable t = e; t != null; t = t.getCause() == t ? null : t.getCause()) {
            if (t instanceof OutOfMemoryError || t instanceof StackOverflowError) {
                return (VirtualMachineError) t;
            }
        }
        return null;
    }

    private static String subcommandName(CommandLine commandLine) {
        return commandLine == null || commandLine.getParent() == null ? "" : commandLine.getCommandName() + " ";
    }

    private static boolean debugWanted() {
        return "1".equals(System.getenv("LASS_DEBUG")) || SunflowLog.install().verbosity() >= 4;
    }

    private static String messageOf(Throwable e) {
        String message = e.getMessage();
        return message == null || message.isBlank() ? e.toString() : message;
    }

    /** Keeps an error to one line. */
    static String oneLine(String message) {
        return message == null ? "" : message.replaceAll("\\s*[\\r\\n]+\\s*", " ").trim();
    }

    /** The root command: prints its usage when called without a subcommand. */
    @Command(name = "lass", mixinStandardHelpOptions = true, versionProvider = Version.class,
            description = "Learned adaptive supersampling for the Sunflow ray tracer.",
            footer = "Run 'lass COMMAND --help' for a command's flags.")
    static final class LassCommand implements Runnable {
        @CommandLine.Spec
        CommandLine.Model.CommandSpec spec;

        @Override
        public void run() {
            spec.commandLine().usage(spec.commandLine().getOut());
        }
    }

    /** The version the build wrote from the pom ({@code version.properties}, filtered by Maven). */
    static final class Version implements CommandLine.IVersionProvider {
        @Override
        public String[] getVersion() throws java.io.IOException {
            java.util.Properties p = new java.util.Properties();
            try (java.io.InputStream in = Main.class.getResourceAsStream("version.properties")) {
                if (in == null) {
                    throw new java.io.IOException("the build wrote no version.properties: rebuild with ./lass");
                }
                p.load(in);
            }
            return new String[] {"lass " + p.getProperty("version")};
        }
    }
}
