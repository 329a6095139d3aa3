package org.lass.spark;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;

import org.junit.jupiter.api.Test;
import org.lass.testkit.ProjectDir;

/**
 * The Java 17 {@code --add-opens} list has one source, pom.xml's {@code spark.opens}, which the
 * build copies into {@code org/lass/spark/add-opens.txt}; the launcher reads that file. The
 * driver's executor flags ({@link SparkRender#JAVA_OPENS}) are still a copy until the render
 * pipeline change lets SparkRender read the resource: this keeps the copy equal.
 */
class SparkOpensTest {
    static String resource() throws IOException {
        try (InputStream in = SparkOpensTest.class.getClassLoader().getResourceAsStream("org/lass/spark/add-opens.txt")) {
            assertNotNull(in, "org/lass/spark/add-opens.txt is not on the classpath");
            return new String(in.readAllBytes(), StandardCharsets.UTF_8).trim();
        }
    }

    @Test
    void theResourceHoldsThePomsList() throws IOException {
        String opens = resource();
        assertFalse(opens.contains("${"), "the resource was not filtered: " + opens);
        assertEquals(12, opens.split("\\s+").length, opens);
    }

    @Test
    void sparkRenderUsesTheSameList() throws IOException {
        assertEquals(resource(), SparkRender.JAVA_OPENS);
    }

    @Test
    void theLauncherHasNoListOfItsOwn() throws IOException {
        String launcher = Files.readString(ProjectDir.resolve("lass"));
        assertFalse(launcher.contains("sun.nio.ch"), "the launcher must read add-opens.txt, not list the flags");
    }
}
