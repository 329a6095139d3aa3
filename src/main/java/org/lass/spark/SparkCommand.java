package org.lass.spark;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.function.Consumer;
import java.util.function.Supplier;

import org.lass.render.Io;
import org.lass.render.RenderJob;
import org.lass.render.RenderResult;
import org.lass.render.ResultJson;
import org.lass.render.SummaryText;
import org.lass.render.UsageException;

import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code lass spark SCENE [render flags] [--master URL] [--tiles N] -o FILE}: renders a frame on
 * Apache Spark, whole buckets per task, and writes the same image a local {@code lass render}
 * with the same flags writes. The render flags are lass render's, parsed with this command's in one
 * parse (the front end adds them as mixins, {@link #commandLine}) and translated by it into the job.
 * This class touches no Spark type, so {@code lass} starts without Spark on the class path;
 * {@link SparkRender} does the work once Spark is there.
 */
@Command(name = "spark", mixinStandardHelpOptions = true, separator = " ", sortOptions = false,
        description = {"Render a scene on Apache Spark: tasks of whole buckets, each executor loads the scene (its"
            + " folder is shipped with the job) and renders its buckets with lass's sampler; the driver assembles and"
            + " writes the image, equal byte for byte to lass render with the same flags.",
            "SCENE and the render flags are those of 'lass render' (-o FILE is required); without a policy flag the"
                + " policy is contrast, which equals Sunflow's bucket sampler."})
public final class SparkCommand implements Callable<Integer> {
    /** Executors wait at most this long by default. */
    static final int DEFAULT_TIMEOUT = 60;

    @Option(names = "--master", paramLabel = "URL",
            description = "Spark master: local[N], local[*], spark://HOST:PORT, yarn, k8s://... Default: spark.master"
                + " when set (spark-submit), else local[*].")
    String master;

    @Option(names = "--tiles", paramLabel = "N",
            description = "Tasks to split the frame into (whole buckets each). Default: 3 per executor core.")
    Integer tiles;

    @Option(names = "--executor-timeout", paramLabel = "S", defaultValue = "" + DEFAULT_TIMEOUT,
            description = "Seconds to wait for a first executor on a cluster master. Default: ${DEFAULT-VALUE}.")
    int executorTimeout = DEFAULT_TIMEOUT;

    @Option(names = "--shared-fs",
            description = "Executors read the scene and model at the driver's paths (a shared file system) instead"
                + " of copies shipped with the job.")
    boolean sharedFs;

    @Option(names = "--conf", paramLabel = "KEY=VALUE",
            description = "A Spark setting (repeatable), as spark-submit's --conf.")
    List<String> conf = new ArrayList<>();

    @Option(names = "--json", description = "Print the result as JSON instead of the text summary: one object on one"
            + " line per frame, on standard output, as lass render --json prints it, with a 'spark' object (master,"
            + " executors, tasks, what was shipped, each stage's seconds, the driver's learning, failed task attempts).")
    boolean json;

    /** Sees every result {@link #call} prints (null: none), for in-process callers of the command line. */
    private Consumer<RenderResult> printed;

    private final Io io;
    /** The front end's translation of the render flags parsed with this command into a job (null: {@link #run}'s). */
    private final Supplier<RenderJob> renderFlags;
    /** The job, when a caller gives it typed instead of as render flags. */
    private RenderJob job;

    public SparkCommand(Io io, Supplier<RenderJob> renderFlags) {
        this.io = io;
        this.renderFlags = renderFlags;
    }

    /**
     * {@code lass spark} of a typed job on {@code master} (null: the default), as the command would run
     * it (its summary printed to {@code io}); returns the results, one per frame.
     */
    public static List<RenderResult> run(RenderJob job, String master, Io io) {
        SparkCommand command = new SparkCommand(io, null);
        command.job = job;
        command.master = master;
        List<RenderResult> results = new ArrayList<>();
        command.onPrinted(results::add).call();
        return List.copyOf(results);
    }

    /** Hands every result {@link #call} prints to {@code consumer} too; returns this command. */
    public SparkCommand onPrinted(Consumer<RenderResult> consumer) {
        this.printed = consumer;
        return this;
    }

    /** The job to render: the given one, or the render flags translated. */
    RenderJob job() {
        return job != null ? job : renderFlags.get();
    }

    /**
     * The command line of {@code command} with the front end's render flags ({@code renderFlags}:
     * picocli mixins, the objects {@code command}'s translation reads) parsed beside its own.
     */
    public static picocli.CommandLine commandLine(SparkCommand command, Object... renderFlags) {
        picocli.CommandLine commandLine = new picocli.CommandLine(command);
        for (Object flags : renderFlags) {
            commandLine.addMixin(flags.getClass().getSimpleName(), flags);
        }
        return commandLine;
    }

    @Override
    public Integer call() {
        if (tiles != null && tiles < 1) {
            throw new UsageException("--tiles must be at least 1, got " + tiles);
        }
        if (executorTimeout < 1) {
            throw new UsageException("--executor-timeout must be at least 1 second, got " + executorTimeout);
        }
        for (String setting : conf) {
            if (setting.indexOf('=') < 1) {
                throw new UsageException("--conf takes KEY=VALUE, got '" + setting + "'");
            }
        }
        try {
            Class.forName("org.apache.spark.SparkContext", false, SparkCommand.class.getClassLoader());
        } catch (ClassNotFoundException e) {
            throw new UsageException("Spark is not on the class path: run lass spark through ./lass (which adds it),"
                + " or spark-submit the lass jar (see README, Spark)");
        }
        SparkRender.run(this, io, this::print);
        return 0;
    }

    /** The text summary, or with {@code --json} the same result as one line of JSON. */
    private void print(RenderResult result) {
        io.out().print(json ? ResultJson.write(result) + System.lineSeparator() : SummaryText.of(result).format());
        if (printed != null) {
            printed.accept(result);
        }
    }
}
