package org.lass.model;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.util.concurrent.ThreadLocalRandom;

/**
 * Atomic file output: write to a temp file in the target's folder, then rename it onto the
 * target. Temp files are created with the default permissions (unlike
 * {@link Files#createTempFile}, which makes them owner-only), so the result is as readable as any
 * other file the user writes.
 */
public final class AtomicFiles {
    private AtomicFiles() {
    }

    /**
     * Creates and opens a new temp file beside {@code target}; {@code what} names the file in errors
     * ("ARFF", "model").
     */
    public static Path createTempBeside(Path target, String what) throws IOException {
        Path dir = target.toAbsolutePath().getParent();
        if (dir == null || !Files.isDirectory(dir)) {
            throw new IOException("cannot write " + what + " " + target + ": folder " + dir + " does not exist");
        }
        if (Files.isDirectory(target)) {
            throw new IOException("cannot write " + what + " " + target + ": it is a folder");
        }
        for (int attempt = 0; ; attempt++) {
            Path temp = dir.resolve("." + target.getFileName() + "." + Long.toHexString(ThreadLocalRandom.current().nextLong()) + ".tmp");
            try {
                Files.newOutputStream(temp, StandardOpenOption.CREATE_NEW, StandardOpenOption.WRITE).close();
                return temp;
            } catch (FileAlreadyExistsException e) {
                if (attempt > 10) {
                    throw e;
                }
            } catch (AccessDeniedException e) {
                throw new IOException("cannot write " + what + " " + target + ": folder " + dir + " is not writable", e);
            } catch (IOException e) {
                throw new IOException("cannot write " + what + " " + target + ": " + e.getMessage(), e);
            }
        }
    }

    /** Renames {@code temp} onto {@code target}, replacing it atomically. */
    public static void commit(Path temp, Path target) throws IOException {
        Files.move(temp, target, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
    }

    /** Writes a text file atomically (UTF-8). */
    public static void writeString(Path target, String text, String what) throws IOException {
        Path temp = createTempBeside(target, what);
        try {
            try (OutputStream out = Files.newOutputStream(temp)) {
                out.write(text.getBytes(StandardCharsets.UTF_8));
            }
            commit(temp, target);
        } finally {
            Files.deleteIfExists(temp);
        }
    }
}
