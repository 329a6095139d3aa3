package org.lass.training;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.lass.io.JsonText;
import org.lass.testkit.ProjectDir;

/**
 * The training pass streams: a training render whose instances, held in memory, would need several
 * times the heap runs in a forked JVM with a small {@code -Xmx}.
 */
class StreamingMemoryTest {
    private static final int HEAP_MB = 64;

    @TempDir
    Path folder;

    @Test
    @Timeout(value = 5, unit = TimeUnit.MINUTES)
    void trainingRenderRunsInASmallHeap() throws IOException, InterruptedException {
        Path project = ProjectDir.path();
        Path model = folder.resolve("m.model");
        Path log = folder.resolve("log.txt");
        Path json = folder.resolve("result.json");
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process p = new ProcessBuilder(java, "-Xmx" + HEAP_MB + "m", "-Djava.awt.headless=true",
            "-cp", System.getProperty("java.class.path"), "org.lass.cli.Main",
            "render", project.resolve("scenes/edges.sc").toString(), "-resolution", "640", "480", "-aa", "0", "2",
            "-threads", "2", "-v", "0", "--train", model.toString(), "--features", "extended", "--classifier", "nb", "--folds", "2",
            "--max-instances", "20000", "--arff", folder.resolve("nodes.arff.gz").toString(), "--json")
            .redirectError(log.toFile()).redirectOutput(json.toFile()).start();
        assertTrue(p.waitFor(4, TimeUnit.MINUTES), "training render did not finish");
        String out = Files.readString(log, StandardCharsets.UTF_8);
        assertEquals(0, p.exitValue(), out);
        // --json: standard output is the result alone, read as a program would.
        Map<String, Object> result = JsonText.readObject(Files.readString(json, StandardCharsets.UTF_8));
        Object dump = ((Map<?, ?>) result.get("lass")).get("trainingDump");
        long instances = ((Number) ((Map<?, ?>) dump).get("instances")).longValue();
        // 19 feature values and a label as doubles, without any object overhead.
        long bytesIfHeld = instances * 20 * Double.BYTES;
        assertTrue(bytesIfHeld > 3L * HEAP_MB * 1024 * 1024,
            instances + " instances would fit in the heap; the test proves nothing");
        assertTrue(Files.size(model) > 0);
        String report = Files.readString(Path.of(model + ".json"));
        assertTrue(report.contains("\"dump\"") && report.contains("instancesPerSecond"), report);
    }
}
