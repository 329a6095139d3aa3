package org.lass.spark;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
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

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.testkit.CliRun;

/**
 * A real standalone Spark cluster on this machine: Spark's {@code Master} and one {@code Worker}
 * in their own JVMs from the Maven class path (SPARK_HOME/jars links to it), lass's classes sent
 * to the executor as an application jar, the job submitted by {@code lass spark --master
 * spark://...}; the image equals a local render byte for byte.
 */
class StandaloneClusterTest {
    static final Path PROJECT = SparkRenderTest.PROJECT;

    @TempDir
    Path folder;

    private final List<Process> processes = new ArrayList<>();

    @AfterEach
    void stopCluster() throws InterruptedException {
        for (Process p : processes) {
            p.destroy();
        }
        for (Process p : processes) {
            if (!p.waitFor(20, TimeUnit.SECONDS)) {
                p.destroyForcibly();
            }
        }
    }

    @Test
    void aJobOnAStandaloneMasterAndWorkerEqualsALocalRender() throws Exception {
        List<Path> jars = classPathJars();
        Path sparkHome = folder.resolve("spark-home");
        Files.createDirectories(sparkHome.resolve("jars"));
        for (Path jar : jars) {
            Path link = sparkHome.resolve("jars").resolve(jar.getFileName());
            if (!Files.exists(link)) {
                Files.createSymbolicLink(link, jar);
            }
        }
        Path appJar = folder.resolve("lass-classes.jar");
        jar(Path.of(PROJECT.resolve("target/classes").toString()), appJar);

        int masterPort = freePort();
        Process master = start("master", sparkHome, "org.apache.spark.deploy.master.Master",
            "--host", "127.0.0.1", "--port", Integer.toString(masterPort), "--webui-port", Integer.toString(freePort()));
        awaitLog("master", "New state: ALIVE", master);
        Path work = Files.createDirectories(folder.resolve("work"));
        Process worker = start("worker", sparkHome, "org.apache.spark.deploy.worker.Worker",
            "--host", "127.0.0.1", "--cores", "2", "--memory", "1g", "--webui-port", Integer.toString(freePort()),
            "--work-dir", work.toString(), "spark://127.0.0.1:" + masterPort);
        awaitLog("worker", "Successfully registered with master", worker);

        Path local = folder.resolve("local.png");
        Path cluster = folder.resolve("cluster.png");
        String[] flags = {"-filter", "mitchell", "-aa", "0", "1"};
        CliRun r = SparkRenderTest.lass(SparkRenderTest.args("render", SparkRenderTest.SCENE, local, flags));
        assertEquals(0, r.code(), r.err());
        CliRun s = SparkRenderTest.lass(SparkRenderTest.args("spark", SparkRenderTest.SCENE, cluster, flags,
            "--master", "spark://127.0.0.1:" + masterPort, "--executor-timeout", "90",
            "--conf", "spark.jars=" + appJar, "--conf", "spark.driver.host=127.0.0.1",
            "--conf", "spark.driver.bindAddress=127.0.0.1", "--conf", "spark.executor.memory=512m"));
        assertEquals(0, s.code(), s.err() + log("master") + log("worker"));
        assertArrayEquals(Files.readAllBytes(local), Files.readAllBytes(cluster), "cluster image differs");
        // The executor is the worker's JVM, not the driver.
        assertTrue(s.out().matches("(?s).*executors used:\\s+1 \\((?!driver)[^)]*\\).*"), s.out());
    }

    /** The runtime and Spark jars Maven resolved for this build (target/cluster-test-classpath.txt). */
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

    private Process start(String name, Path sparkHome, String mainClass, String... args) throws IOException {
        List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
            "-Xmx512m"));
        command.addAll(List.of(SparkRender.JAVA_OPENS.split(" ")));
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

    private String log(String name) {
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

    private static int freePort() throws IOException {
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
