package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.lass.cli.Args.concat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.io.TempDir;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;

/**
 * Load: several {@code lass render} JVMs side by side writing into one folder, three of them the
 * same file (each replaces it atomically), two an animation each: every image is complete and equal
 * to the same render made in this JVM, and no temporary is left.
 */
@Timeout(value = 180, unit = TimeUnit.SECONDS)
class SideBySideProcessesTest {
    static final String[] SIZE = {"-resolution", "96", "72", "-aa", "0", "1", "-threads", "1", "-v", "0"};

    @TempDir
    Path out;

    @TempDir
    Path ref;

    @Test
    void rendersInParallelProcessesWriteCompleteCorrectImages() throws Exception {
        Path reference = ref.resolve("edges.png");
        // The same render in this JVM, typed (edges.sc at SIZE).
        JobRun.of(Jobs.of("edges.sc").withImage(Jobs.image(96, 72, 0, 1).withThreads(1))
            .withOutputs(Jobs.writing(reference))).result();
        byte[] expected = Files.readAllBytes(reference);

        List<String[]> runs = new ArrayList<>();
        for (int i = 0; i < 3; i++) {
            runs.add(new String[] {"render", MainTest.EDGES, "-o", out.resolve("same.png").toString()});
        }
        runs.add(new String[] {"render", MainTest.EDGES, "-anim", "0", "2", "-o", out.resolve("a.#.png").toString()});
        runs.add(new String[] {"render", MainTest.EDGES, "-anim", "3", "5", "-o", out.resolve("a.#.png").toString()});
        List<Process> processes = new ArrayList<>();
        for (int i = 0; i < runs.size(); i++) {
            List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-Xmx256m", "-XX:TieredStopAtLevel=1", "-Djava.awt.headless=true", "-cp", System.getProperty("java.class.path"),
                "org.lass.cli.Main"));
            command.addAll(List.of(concat(runs.get(i), SIZE)));
            processes.add(new ProcessBuilder(command).redirectErrorStream(true)
                .redirectOutput(ref.resolve("log" + i + ".txt").toFile()).start());
        }
        for (int i = 0; i < processes.size(); i++) {
            Process p = processes.get(i);
            p.waitFor(150, TimeUnit.SECONDS);
            assertEquals(0, p.exitValue(), Files.readString(ref.resolve("log" + i + ".txt"), StandardCharsets.UTF_8));
        }
        List<String> names;
        try (Stream<Path> files = Files.list(out)) {
            names = files.map(p -> p.getFileName().toString()).sorted().toList();
        }
        assertEquals(List.of("a.0000.png", "a.0001.png", "a.0002.png", "a.0003.png", "a.0004.png", "a.0005.png", "same.png"),
            names, "exactly the images, no temporary");
        for (String name : names) {
            assertArrayEquals(expected, Files.readAllBytes(out.resolve(name)), name + " differs from the reference render");
        }
    }
}
