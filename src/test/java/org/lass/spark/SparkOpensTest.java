package org.lass.spark;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;
import org.lass.testkit.ProjectDir;

/**
 * The Java 17 {@code --add-opens} list has one source, pom.xml's {@code spark.opens} (Surefire's
 * argLine reads it there), which the build copies into {@code org/lass/spark/add-opens.txt}; the
 * launcher and the Spark driver's executor flags ({@link JavaOpens}) read that file. Nothing else
 * may hold a list of its own.
 */
class SparkOpensTest {
    @Test
    void theResourceHoldsThePomsList() throws IOException {
        Matcher m = Pattern.compile("<spark\\.opens>([^<]*)</spark\\.opens>").matcher(Files.readString(ProjectDir.resolve("pom.xml")));
        assertTrue(m.find(), "pom.xml has no spark.opens property");
        String opens = JavaOpens.flags();
        assertEquals(String.join(" ", m.group(1).trim().split("\\s+")), opens);
        assertEquals(12, opens.split(" ").length, opens);
    }

    @Test
    void noSourceHasAListOfItsOwn() throws IOException {
        for (String file : new String[] {"lass", "src/main/java/org/lass/spark/SparkRender.java"}) {
            String text = Files.readString(ProjectDir.resolve(file));
            assertFalse(text.contains("sun.util.calendar"), file + " must read add-opens.txt, not list the flags");
        }
    }
}
