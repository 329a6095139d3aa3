package org.lass.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class AtomicFileTest {
    @TempDir
    Path dir;

    private List<Path> files() throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.sorted().toList();
        }
    }

    @Test
    void aFailedWriteLeavesTheOldFileAndNoTemporary() throws IOException {
        Path target = dir.resolve("report.json");
        AtomicFile.writeString(target, "old", "report");
        IOException e = assertThrows(IOException.class, () -> AtomicFile.write(target, "report", out -> {
            out.write("half".getBytes());
            throw new IOException("disk full");
        }));
        assertEquals("disk full", e.getMessage());
        assertEquals("old", Files.readString(target));
        assertEquals(List.of(target), files(), "no temporary file left");
        AtomicFile.writeString(target, "new", "report");
        assertEquals("new", Files.readString(target));
        assertEquals(List.of(target), files());
    }

    @Test
    void missingFolderAndFolderTargetsAreNamed() {
        IOException missing = assertThrows(IOException.class,
            () -> AtomicFile.writeString(dir.resolve("none/x.txt"), "x", "summary"));
        assertTrue(missing.getMessage().startsWith("cannot write summary " + dir.resolve("none/x.txt") + ": folder"),
            missing.getMessage());
        IOException folder = assertThrows(IOException.class, () -> AtomicFile.writeString(dir, "x", "summary"));
        assertTrue(folder.getMessage().endsWith("it is a folder"), folder.getMessage());
    }

    @Test
    void temporaryKeepsTheSuffixAndStartsWithADot() throws IOException {
        Path target = dir.resolve("image.png");
        try (AtomicFile file = AtomicFile.beside(target, "image", ".png")) {
            String name = file.temp().getFileName().toString();
            assertTrue(name.startsWith(".image.png." + ProcessHandle.current().pid() + "-") && name.endsWith(".tmp.png"), name);
            assertTrue(Files.exists(file.temp()));
        }
        assertEquals(List.of(), files(), "closed without commit: nothing left");
    }

    @Test
    void aReservedTemporaryExistsOnlyFromCreateToCommit() throws IOException {
        Path target = dir.resolve("frame.png");
        try (AtomicFile file = AtomicFile.reserve(target, "image", "")) {
            assertEquals(List.of(), files(), "reserving makes no file");
            String name = file.temp().getFileName().toString();
            assertTrue(name.matches("\\.frame\\.png\\.\\d+-[0-9a-f]+\\.tmp"), name);
            file.create();
            assertEquals(List.of(file.temp()), files());
            Files.writeString(file.temp(), "image");
            file.commit();
        }
        assertEquals(List.of(target), files());
    }

    @Test
    void temporariesOfDeadProcessesAreDeletedAndOthersKept() throws Exception {
        Process ended = new ProcessBuilder("true").start();
        ended.waitFor();
        long dead = ended.pid();
        Path target = dir.resolve("frame.png");
        Path stale = Files.writeString(dir.resolve(".frame.png." + dead + "-3fa9.tmp"), "half an image");
        Path staleSuffixed = Files.writeString(dir.resolve(".frame.png." + dead + "-3fb0.tmp.png"), "half");
        Path live = Files.writeString(dir.resolve(".frame.png." + ProcessHandle.current().pid() + "-77.tmp"), "being written");
        Path notOurs = Files.writeString(dir.resolve(".frame.png.backup.tmp"), "someone else's");
        Path otherTarget = Files.writeString(dir.resolve(".other.png." + dead + "-1.tmp"), "another image's");
        AtomicFile.writeString(target, "image", "image");
        assertFalse(Files.exists(stale), "dead process's temporary kept");
        assertFalse(Files.exists(staleSuffixed), "dead process's temporary kept");
        assertTrue(Files.exists(live) && Files.exists(notOurs) && Files.exists(otherTarget), files().toString());
        assertEquals("image", Files.readString(target));
    }
}
