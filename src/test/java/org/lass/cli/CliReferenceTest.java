package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;

import org.junit.jupiter.api.Test;
import org.lass.io.AtomicFile;
import org.lass.render.Io;
import org.lass.testkit.ProjectDir;

/** docs/cli.md is generated from picocli's usage help; this fails when it no longer matches the code. */
class CliReferenceTest {
    @Test
    void docsCliMdMatchesTheCommands() throws Exception {
        Path doc = ProjectDir.path().resolve("docs/cli.md");
        String generated = CliReference.markdown();
        if (Boolean.getBoolean("lass.updateCliDoc")) {
            AtomicFile.writeString(doc, generated, "command-line reference");
        }
        assertTrue(Files.exists(doc), doc + " is missing: run mvn -B -q verify -Dtest=CliReferenceTest -Dlass.updateCliDoc=true");
        assertEquals(generated, Files.readString(doc),
            "docs/cli.md is stale: run mvn -B -q verify -Dtest=CliReferenceTest -Dlass.updateCliDoc=true");
    }

    @Test
    void everyCommandHasASection() {
        String generated = CliReference.markdown();
        for (String command : Main.commandLine(new Io(System.out, System.err)).getSubcommands().keySet()) {
            assertTrue(generated.contains("\n## lass " + command + "\n"), command);
        }
    }
}
