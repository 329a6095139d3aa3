package org.lass.spark;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.OutputStream;
import java.net.ServerSocket;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.jar.JarEntry;
import java.util.jar.JarOutputStream;
import java.util.stream.Stream;

/**
 * A real standalone Spark cluster on this machine for tests: Spark's {@code Master} and
 * {@code Worker} in their own JVMs from the Maven class path (SPARK_HOME/jars links to it), and
 * lass's classes as an application jar for the executors. {@link #close()} stops every process.
 */
final class SparkCluster implements AutoCloseable {
    static final Path PROJECT = SparkRenderTest.PROJECT;

    private final Path folder;
    private final Path sparkHome;
    private final List<Process> processes = new ArrayList<>();
    final Path appJar;
    final Path work;
    int masterPort;
    Process master;
    Process worker;

    SparkCluster(Path folder) throws IOException {
        this.folder = folder;
        sparkHome = folder.resolve("spark-home");
        Files.createDirectories(sparkHome.resolve("jars"));
        for (Path jar : classPathJars()) {
            Path link = sparkHome.resolve("jars").resolve(jar.getFileName());
            if (!Files.exists(link)) {
                Files.createSymbolicLink(link, jar);
            }
        }
        appJar = folder.resolve("lass-classes.jar");
        jar(Path.of(PROJECT.resolve("target/classes").toString()), appJar);
        work = Files.createDirectories(folder.resolve("work"));
    }

    /** Starts the master and one worker with {@code cores} cores, and waits until the worker registered. */
    SparkCluster start(int cores) throws Exception {
        masterPort = freePort();
        master = start("master", "org.apache.spark.deploy.master.Master",
            "--host", "127.0.0.1", "--port", Integer.toString(masterPort), "--webui-port", Integer.toString(freePort()));
        awaitLog("master", "New state: ALIVE", master);
        worker = start("worker", "org.apache.spark.deploy.worker.Worker",
            "--host", "127.0.0.1", "--cores", Integer.toString(cores), "--memory", "1g", "--webui-port",
            Integer.toString(freePort()), "--work-dir", work.toString(), url());
        awaitLog("worker", "Successfully registered with master", worker);
        return this;
    }

    String url() {
        return "spark://127.0.0.1:" + masterPort;
    }

    /** The flags a {@code lass spark} run on this cluster needs. */
    SparkRuns.Settings settings(int executorTimeout) {
        return SparkRuns.Settings.on(url()).withExecutorTimeout(executorTimeout).withConf("spark.jars=" + appJar,
            "spark.driver.host=127.0.0.1", "spark.driver.bindAddress=127.0.0.1", "spark.executor.memory=512m");
    }

    /** The executor JVMs the worker started and that are running now. */
    List<ProcessHandle> executors() {
        return worker.descendants().filter(p -> p.isAlive() && p.info().commandLine().orElse("")
            .contains("CoarseGrainedExecutorBackend")).toList();
    }

    /** The executors' standard error files (Spark logs {@code Running task} there at INFO). */
    List<Path> executorLogs() throws IOException {
        try (Stream<Path> files = Files.walk(work)) {
            return files.filter(p -> p.getFileName().toString().equals("stderr")).sorted().toList();
        }
    }

    /** Waits until an executor started after {@code before} logs that it runs a task; returns its log. */
    Path awaitRunningTask(List<Path> before, long seconds) throws Exception {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(seconds);
        while (System.nanoTime() < deadline) {
            for (Path log : executorLogs()) {
                if (!before.contains(log) && Files.readString(log).contains("Running task")) {
                    return log;
                }
            }
            Thread.sleep(50);
        }
        throw new AssertionError("no executor ran a task within " + seconds + " s" + log("worker"));
    }

    private static List<Path> classPathJars() throws IOException {
        Path list = PROJECT.resolve("target/cluster-test-classpath.txt");
        assertTrue(Files.exists(list), "missing " + list + " (written by Maven's process-test-classes phase)");
        List<Path> jars = new ArrayList<>();
        for (String entry : Files.readString(list).trim().split(java.io.File.pathSeparator)) {
            if (entry.endsWith(".jar")) {
                jars.add(Path.of(entry));
            }
        }
        return jars;
    }

    private Process start(String name, String mainClass, String... args) throws IOException {
        List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
            "-Xmx512m"));
        command.addAll(List.of(JavaOpens.flags().split(" ")));
        command.add("-cp");
        command.add(sparkHome.resolve("jars").toString() + "/*");
        command.add(mainClass);
        command.addAll(List.of(args));
        ProcessBuilder builder = new ProcessBuilder(command);
        builder.environment().put("SPARK_HOME", sparkHome.toString());
        builder.environment().put("SPARK_SCALA_VERSION", "2.13");
        builder.environment().put("SPARK_LOCAL_IP", "127.0.0.1");
        builder.redirectErrorStream(true);
        builder.redirectOutput(folder.resolve(name + ".log").toFile());
        Process process = builder.start();
        processes.add(process);
        return process;
    }

    String log(String name) {
        try {
            String text = Files.readString(folder.resolve(name + ".log"));
            return "\n--- " + name + " log (end) ---\n" + text.substring(Math.max(0, text.length() - 4000));
        } catch (IOException e) {
            return "";
        }
    }

    /** Waits until the process's log shows {@code line} (Spark logs its state changes at INFO). */
    private void awaitLog(String name, String line, Process process) throws Exception {
        long deadline = System.nanoTime() + TimeUnit.SECONDS.toNanos(90);
        Path file = folder.resolve(name + ".log");
        while (System.nanoTime() < deadline) {
            assertTrue(process.isAlive(), "the " + name + " exited" + log(name));
            if (Files.exists(file) && Files.readString(file).contains(line)) {
                return;
            }
            Thread.sleep(100);
        }
        throw new AssertionError("the " + name + " never logged '" + line + "'" + log(name));
    }

    @Override
    public void close() throws InterruptedException {
        List<ProcessHandle> children = new ArrayList<>();
        for (Process p : processes) {
            p.descendants().forEach(children::add);
            p.destroy();
        }
        for (Process p : processes) {
            if (!p.waitFor(20, TimeUnit.SECONDS)) {
                p.destroyForcibly();
            }
        }
        for (ProcessHandle child : children) {
            child.destroyForcibly();
        }
    }

    static int freePort() throws IOException {
        try (ServerSocket socket = new ServerSocket(0)) {
            return socket.getLocalPort();
        }
    }

    private static void jar(Path classes, Path target) throws IOException {
        try (OutputStream file = Files.newOutputStream(target); JarOutputStream jar = new JarOutputStream(file);
             Stream<Path> paths = Files.walk(classes)) {
            for (Path p : (Iterable<Path>) paths.filter(Files::isRegularFile).sorted()::iterator) {
                jar.putNextEntry(new JarEntry(classes.relativize(p).toString().replace('\\', '/')));
                jar.write(Files.readAllBytes(p));
                jar.closeEntry();
            }
        }
    }
}
