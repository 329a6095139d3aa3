package org.lass.spark;

import org.apache.spark.SparkConf;
import org.apache.spark.api.java.JavaSparkContext;
import org.lass.render.BucketRender;
import org.lass.render.UsageException;

/**
 * Starting Spark for the driver: Spark's logs quietened, the configuration from the command's
 * flags, the context started (given up after the executor timeout on a cluster master), and the
 * wait for a first executor.
 */
final class SparkStart {
    private static final String LOG_CONFIG = "org/lass/spark/log4j2-lass.properties";

    private SparkStart() {
    }

    /** Points log4j at lass's quiet configuration, unless the user named one. */
    static void quietSparkLogs() {
        if (System.getProperty("log4j2.configurationFile") == null) {
            System.setProperty("log4j2.configurationFile", "classpath:" + LOG_CONFIG);
        }
    }

    /** Spark's configuration: the command's {@code --conf} settings, its master and lass's defaults. */
    static SparkConf conf(SparkCommand command, BucketRender render) {
        SparkConf conf = new SparkConf();
        for (String setting : command.conf) {
            int eq = setting.indexOf('=');
            conf.set(setting.substring(0, eq), setting.substring(eq + 1));
        }
        String master = command.master != null ? command.master : conf.get("spark.master", "local[*]");
        conf.setMaster(master);
        conf.setIfMissing("spark.app.name", "lass spark " + render.scene().getFileName());
        conf.setIfMissing("spark.ui.enabled", "false");
        conf.setIfMissing("spark.ui.showConsoleProgress", "false");
        String opens = conf.get("spark.executor.extraJavaOptions", "");
        if (!opens.contains("--add-opens=java.base/sun.nio.ch")) {
            conf.set("spark.executor.extraJavaOptions", (opens + " " + JavaOpens.flags()).trim());
        }
        String jars = System.getProperty("lass.spark.jars");
        if (!master.startsWith("local") && !conf.contains("spark.jars") && jars != null && !jars.isBlank()) {
            conf.set("spark.jars", String.join(",", jars.split(java.io.File.pathSeparator)));
        }
        return conf;
    }

    /**
     * Starts Spark. On a cluster master the start itself waits for the master to register the
     * application (Spark gives up only after a minute), so it runs in a thread of its own and is
     * given up after {@code timeoutSeconds}; a context that completes after that is stopped.
     */
    static JavaSparkContext startSpark(SparkConf conf, String master, int timeoutSeconds) {
        if (master.startsWith("local")) {
            return construct(conf, master);
        }
        java.util.concurrent.CompletableFuture<JavaSparkContext> start = new java.util.concurrent.CompletableFuture<>();
        Thread thread = new Thread(() -> {
            try {
                start.complete(construct(conf, master));
            } catch (RuntimeException e) {
                start.completeExceptionally(e);
            }
        }, "lass-spark-start");
        thread.setDaemon(true);
        thread.start();
        try {
            return start.get(timeoutSeconds, java.util.concurrent.TimeUnit.SECONDS);
        } catch (java.util.concurrent.TimeoutException e) {
            start.thenAccept(JavaSparkContext::stop);
            throw new SparkFailure("no Spark master at " + master + " registered the job within " + timeoutSeconds
                + " s (is the master up and reachable? see --executor-timeout)", null);
        } catch (java.util.concurrent.ExecutionException e) {
            throw (RuntimeException) e.getCause();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new SparkFailure("interrupted while starting Spark", e);
        }
    }

    private static JavaSparkContext construct(SparkConf conf, String master) {
        try {
            return new JavaSparkContext(conf);
        } catch (Exception | ExceptionInInitializerError e) { // Scala throws SparkException unchecked
            String message = SparkFailure.sparkMessage(e);
            if (message.contains("Master URL")) {
                throw new UsageException("unknown Spark master URL '" + master + "' (expected local[N], local[*],"
                    + " spark://HOST:PORT, yarn or k8s://HOST:PORT): " + message);
            }
            throw new SparkFailure("cannot start Spark with master " + master + ": " + message, e);
        }
    }

    /** On a cluster master: waits until an executor has registered, or fails after the timeout. */
    static void awaitExecutors(JavaSparkContext sc, String master, int timeoutSeconds) {
        if (master.startsWith("local")) {
            return;
        }
        long deadline = System.nanoTime() + timeoutSeconds * 1_000_000_000L;
        while (System.nanoTime() < deadline) {
            if (sc.sc().isStopped()) {
                throw new SparkFailure("Spark stopped while waiting for executors at " + master
                    + " (is the master reachable?)", null);
            }
            if (sc.sc().statusTracker().getExecutorInfos().length > 1) {
                return;
            }
            try {
                Thread.sleep(100);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new SparkFailure("interrupted while waiting for executors", e);
            }
        }
        throw new SparkFailure("no Spark executor registered with " + master + " within " + timeoutSeconds
            + " s (is the master up, with a worker that has free cores and memory? see --executor-timeout)", null);
    }
}
