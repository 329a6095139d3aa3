package org.lass.spark;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.WeakHashMap;

import org.apache.spark.SparkContext;
import org.apache.spark.scheduler.SparkListener;
import org.apache.spark.scheduler.SparkListenerExecutorAdded;
import org.apache.spark.scheduler.SparkListenerExecutorRemoved;
import org.apache.spark.scheduler.SparkListenerTaskEnd;
import org.lass.render.SparkResult;

/**
 * What happened to the executors and task attempts of one Spark context, for the driver of
 * {@code lass spark}: failed attempts that Spark retried (counted and named in the summary), and a
 * watchdog for a job whose executors are all gone. Spark itself waits for ever for executors to
 * come back; on a cluster master, when no executor has been registered for the executor timeout while
 * a stage runs, the watch cancels the job and {@link #cause()} says why, naming the executors lost.
 */
final class ExecutorWatch extends SparkListener {
    private static final Map<SparkContext, ExecutorWatch> WATCHES = new WeakHashMap<>();

    private final SparkContext sc;
    private final boolean cluster;
    private final long timeoutNanos;
    private final List<SparkResult.FailedAttempt> failedAttempts = new ArrayList<>();
    private final List<String> lost = new ArrayList<>();
    private volatile String cause;

    private ExecutorWatch(SparkContext sc, boolean cluster, int timeoutSeconds) {
        this.sc = sc;
        this.cluster = cluster;
        this.timeoutNanos = Math.max(1, timeoutSeconds) * 1_000_000_000L;
    }

    /** Watches {@code sc} from now on; {@code timeoutSeconds} is {@code --executor-timeout}. */
    static ExecutorWatch install(SparkContext sc, String master, int timeoutSeconds) {
        ExecutorWatch watch = new ExecutorWatch(sc, !master.startsWith("local"), timeoutSeconds);
        sc.addSparkListener(watch);
        synchronized (WATCHES) {
            WATCHES.put(sc, watch);
        }
        return watch;
    }

    /** The watch of {@code sc}, or null. */
    static ExecutorWatch of(SparkContext sc) {
        synchronized (WATCHES) {
            return WATCHES.get(sc);
        }
    }

    @Override
    public synchronized void onTaskEnd(SparkListenerTaskEnd end) {
        if (!end.taskInfo().successful() && !end.taskInfo().killed()) {
            String reason = end.reason() == null ? "failed" : oneLine(end.reason().toString());
            failedAttempts.add(new SparkResult.FailedAttempt(end.taskInfo().index(), end.taskInfo().attemptNumber(),
                end.taskInfo().executorId(), reason));
        }
    }

    @Override
    public synchronized void onExecutorRemoved(SparkListenerExecutorRemoved removed) {
        lost.add("executor " + removed.executorId() + " (" + oneLine(String.valueOf(removed.reason())) + ")");
    }

    @Override
    public void onExecutorAdded(SparkListenerExecutorAdded added) {
    }

    /** Failed task attempts so far (Spark retried them, or the job failed). */
    synchronized List<SparkResult.FailedAttempt> failedAttempts() {
        return List.copyOf(failedAttempts);
    }

    /** Why the watch cancelled the running job, or null. */
    String cause() {
        return cause;
    }

    /**
     * Runs {@code job} (a Spark action) with the watchdog on: on a cluster, a stretch of {@code
     * --executor-timeout} seconds without any executor cancels every job of the context.
     */
    <T> T during(java.util.function.Supplier<T> job) {
        if (!cluster) {
            return job.get();
        }
        cause = null;
        Thread dog = new Thread(this::watch, "lass-executor-watch");
        dog.setDaemon(true);
        dog.start();
        try {
            return job.get();
        } finally {
            dog.interrupt();
        }
    }

    private void watch() {
        long noneSince = -1;
        while (!Thread.currentThread().isInterrupted() && !sc.isStopped()) {
            boolean none = sc.statusTracker().getExecutorInfos().length <= 1; // the driver is listed too
            long now = System.nanoTime();
            if (!none) {
                noneSince = -1;
            } else if (noneSince < 0) {
                noneSince = now;
            } else if (now - noneSince >= timeoutNanos) {
                String last;
                synchronized (this) {
                    last = lost.isEmpty() ? "none had registered" : "lost " + String.join(", ", lost);
                }
                cause = String.format(Locale.ROOT, "no Spark executor left for the job (%s) and none registered again"
                    + " within %d s (see --executor-timeout); the frame is not written", last, timeoutNanos / 1_000_000_000L);
                sc.cancelAllJobs();
                return;
            }
            try {
                Thread.sleep(200);
            } catch (InterruptedException e) {
                return;
            }
        }
    }

    private static String oneLine(String text) {
        return text.replaceAll("\\s*[\\r\\n]+\\s*", " ").trim();
    }
}
