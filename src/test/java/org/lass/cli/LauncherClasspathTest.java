package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.zip.ZipFile;
import org.junit.jupiter.api.Test;
import org.lass.testkit.ProjectDir;

/**
 * The launcher's class path ({@code target/classpath.txt}, what {@code ./lass} runs with) holds
 * only jars a zip reader opens: Weka's class discovery opens every entry as one and prints a
 * stack trace for any other file (a {@code .pom} of a pom-type dependency did, for
 * {@code --classifier rf}).
 */
class LauncherClasspathTest {
    @Test
    void everyEntryOpensAsAJar() throws IOException {
        Path list = ProjectDir.path().resolve("target/classpath.txt");
        assertTrue(Files.exists(list), "missing " + list + " (written by Maven's process-test-classes phase)");
        List<String> bad = new ArrayList<>();
        String[] entries = Files.readString(list).trim().split(java.io.File.pathSeparator);
        for (String entry : entries) {
            try (ZipFile zip = new ZipFile(entry)) {
                if (zip.size() == 0) {
                    bad.add(entry + " (empty)");
                }
            } catch (IOException e) {
                bad.add(entry + " (" + e.getMessage() + ")");
            }
        }
        assertTrue(entries.length > 10, "a class path of " + entries.length + " entries");
        assertTrue(bad.isEmpty(), "class path entries that are not jars: " + bad);
    }
}
