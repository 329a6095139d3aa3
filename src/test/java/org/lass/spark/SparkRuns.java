package org.lass.spark;

import java.util.ArrayList;
import java.util.List;

import org.lass.render.Io;
import org.lass.render.RenderJob;
import org.lass.render.RenderResult;
import org.lass.testkit.Failure;
import org.lass.testkit.JobRun;

/**
 * {@code lass spark} of a typed {@link RenderJob} in this JVM, with the command's own settings
 * (master, tiles, executor timeout, Spark settings) set as fields, not parsed: the Spark tests' way
 * to run a job, as {@link JobRun} is the local tests'. {@link SparkCommand#run(RenderJob, String,
 * org.lass.render.Io)} would do for a master alone, but leaves the executor timeout at 0 (its default
 * comes from picocli), so every job through it fails "--executor-timeout must be at least 1 second,
 * got 0".
 */
public final class SparkRuns {
    private SparkRuns() {
    }

    /**
     * What {@code lass spark} takes besides the job.
     *
     * @param tiles tasks to split a frame into, or null for the command's default
     * @param executorTimeout seconds to wait for a first executor on a cluster master
     * @param conf Spark settings, {@code KEY=VALUE} as {@code --conf} takes them
     */
    public record Settings(String master, Integer tiles, int executorTimeout, List<String> conf) {
        public Settings {
            conf = List.copyOf(conf);
        }

        /** On {@code master} with the command's defaults. */
        public static Settings on(String master) {
            return new Settings(master, null, SparkCommand.DEFAULT_TIMEOUT, List.of());
        }

        public Settings withTiles(Integer n) {
            return new Settings(master, n, executorTimeout, conf);
        }

        public Settings withExecutorTimeout(int seconds) {
            return new Settings(master, tiles, seconds, conf);
        }

        /** These settings with {@code more} Spark settings after the ones they have. */
        public Settings withConf(String... more) {
            List<String> all = new ArrayList<>(conf);
            all.addAll(List.of(more));
            return new Settings(master, tiles, executorTimeout, all);
        }
    }

    /** {@code job} on {@code master}, split into the command's default number of tasks. */
    public static JobRun run(RenderJob job, String master) {
        return run(job, Settings.on(master));
    }

    /** {@code job} on {@code master} in {@code tiles} tasks (null: the default), with Spark settings {@code conf}. */
    public static JobRun run(RenderJob job, String master, Integer tiles, String... conf) {
        return run(job, Settings.on(master).withTiles(tiles).withConf(conf));
    }

    /** {@code job} as {@code lass spark} renders it with {@code settings}; what it printed is captured. */
    public static JobRun run(RenderJob job, Settings settings) {
        return JobRun.capture(io -> call(job, settings, io));
    }

    /** How {@code lass spark} refuses {@code job} with {@code settings} (fails when it renders): see {@link Failure}. */
    public static Failure failure(RenderJob job, Settings settings) {
        return JobRun.failure(io -> call(job, settings, io));
    }

    private static List<RenderResult> call(RenderJob job, Settings settings, Io io) {
        SparkCommand command = new SparkCommand(io, () -> job);
        command.master = settings.master();
        command.tiles = settings.tiles();
        command.executorTimeout = settings.executorTimeout();
        command.conf = new ArrayList<>(settings.conf());
        List<RenderResult> results = new ArrayList<>();
        command.onPrinted(results::add).call();
        return List.copyOf(results);
    }
}
