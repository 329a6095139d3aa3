package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.lass.testkit.ProjectDir;

/** {@code lass --version} prints the pom's version, which the build writes; no second copy of it in the code. */
class VersionTest {
    @Test
    void theVersionIsThePoms() throws Exception {
        String pom = Files.readString(ProjectDir.resolve("pom.xml"));
        Matcher m = Pattern.compile("<artifactId>lass</artifactId>\\s*<version>([^<]+)</version>").matcher(pom);
        assertTrue(m.find(), "pom.xml names no version after artifactId lass");
        assertEquals("lass " + m.group(1), new Main.Version().getVersion()[0]);
    }
}
