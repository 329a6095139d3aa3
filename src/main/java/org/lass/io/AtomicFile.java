package org.lass.io;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.util.concurrent.ThreadLocalRandom;

/**
 * lass's one way to write a file: into a temporary file beside the target, then renamed onto it,
 * so a reader sees the old file or the whole new one and a failure leaves no partial output.
 * Temporary files are named {@code .NAME.PID-HEX.tmp} (plus a suffix when the writer picks its
 * format from the name): hidden, never ending in the target's extension (so no {@code *.png} glob
 * takes one for output), and naming the process that writes them. They get default permissions
 * (unlike {@link Files#createTempFile}, which makes them owner-only), so the result is as readable as
 * any other file the user writes.
 *
 * <p>Nothing survives a stopped JVM: temporaries being written are deleted by a shutdown hook
 * (Ctrl-C, {@code kill}), and after a {@code kill -9} the next write of the same target deletes the
 * temporaries of processes that are no longer alive ({@link #cleanStale}). {@link #reserve} names a
 * temporary without creating it, for a writer that fills it only at its very end (an image after its
 * render), so a render that dies first leaves nothing at all.
 *
 * <pre>{@code
 * try (AtomicFile file = AtomicFile.beside(target, "model")) {
 *     write(file.temp());
 *     file.commit();
 * }
 * }</pre>
 */
public final class AtomicFile implements AutoCloseable {
    /** Writes a whole file's content to a stream. */
    @FunctionalInterface
    public interface Content {
        void writeTo(OutputStream out) throws IOException;
    }

    /** Temporaries of this JVM that exist now (created, not yet committed or deleted). */
    private static final java.util.Set<Path> LIVE = new java.util.HashSet<>();
    /** Set by the shutdown hook: no temporary is created or committed after it ran. */
    private static boolean stopping;
    private static Thread hook;

    private final Path target;
    private final Path temp;
    private final String what;
    private boolean created;
    private boolean committed;

    private AtomicFile(Path target, Path temp, String what) {
        this.target = target;
        this.temp = temp;
        this.what = what;
    }

    /**
     * Creates a new temporary file beside {@code target}; {@code what} names the file in errors
     * ("ARFF", "model").
     *
     * @throws IOException naming the target when its folder is missing or not writable, or it is a folder
     */
    public static AtomicFile beside(Path target, String what) throws IOException {
        return beside(target, what, "");
    }

    /** As {@link #beside(Path, String)}, the temporary name ending in {@code suffix} (e.g. ".png"). */
    public static AtomicFile beside(Path target, String what, String suffix) throws IOException {
        AtomicFile file = reserve(target, what, suffix);
        file.create();
        return file;
    }

    /**
     * As {@link #beside(Path, String, String)}, but the temporary file is only named: it is made by
     * {@link #create()}, right before it is written. Checks the folder now.
     */
    public static AtomicFile reserve(Path target, String what, String suffix) throws IOException {
        Path dir = target.toAbsolutePath().getParent();
        if (dir == null || !Files.isDirectory(dir)) {
            throw new IOException("cannot write " + what + " " + target + ": folder " + dir + " does not exist");
        }
        if (Files.isDirectory(target)) {
            throw new IOException("cannot write " + what + " " + target + ": it is a folder");
        }
        cleanStale(target);
        Path temp = dir.resolve(tempPrefix(target) + ProcessHandle.current().pid() + "-"
            + Long.toHexString(ThreadLocalRandom.current().nextLong()) + TEMP_MARK + suffix);
        return new AtomicFile(target, temp, what);
    }

    /** What every temporary name of {@code target} starts with. */
    private static String tempPrefix(Path target) {
        return "." + target.getFileName() + ".";
    }

    private static final String TEMP_MARK = ".tmp";
    private static final java.util.regex.Pattern TEMP_NAME =
        java.util.regex.Pattern.compile("(\\d{1,19})-[0-9a-f]{1,16}\\.tmp(\\.[A-Za-z0-9]{1,8})?");

    /**
     * Deletes the temporaries of {@code target} left by processes that are no longer running (a
     * {@code kill -9}, a power cut): only names this class makes, only when no process with that id
     * runs. A temporary of a live process (this one or another writing the same target) is kept.
     *
     * @return how many were deleted
     */
    public static int cleanStale(Path target) {
        Path dir = target.toAbsolutePath().getParent();
        String prefix = tempPrefix(target);
        int deleted = 0;
        try (java.nio.file.DirectoryStream<Path> files = Files.newDirectoryStream(dir,
                p -> p.getFileName().toString().startsWith(prefix))) {
            for (Path p : files) {
                java.util.regex.Matcher m = TEMP_NAME.matcher(p.getFileName().toString().substring(prefix.length()));
                if (!m.matches() || !Files.isRegularFile(p, java.nio.file.LinkOption.NOFOLLOW_LINKS)) {
                    continue;
                }
                long pid;
                try {
                    pid = Long.parseLong(m.group(1));
                } catch (NumberFormatException e) {
                    continue;
                }
                if (ProcessHandle.of(pid).map(ProcessHandle::isAlive).orElse(false)) {
                    continue;
                }
                if (Files.deleteIfExists(p)) {
                    deleted++;
                }
            }
        } catch (IOException | RuntimeException e) {
            // Cleaning is a courtesy: the write goes on, and the leftovers stay hidden dot files.
        }
        return deleted;
    }

    /** Makes the (empty) temporary file; from now until commit or close it is deleted if the JVM stops. */
    public void create() throws IOException {
        if (created) {
            return;
        }
        Path dir = temp.getParent();
        synchronized (LIVE) {
            if (stopping) {
                throw new IOException("cannot write " + what + " " + target + ": lass is stopping");
            }
            try {
                Files.newOutputStream(temp, StandardOpenOption.CREATE_NEW, StandardOpenOption.WRITE).close();
            } catch (FileAlreadyExistsException e) {
                throw new IOException("cannot write " + what + " " + target + ": temporary " + temp + " exists", e);
            } catch (AccessDeniedException e) {
                throw new IOException("cannot write " + what + " " + target + ": folder " + dir + " is not writable", e);
            } catch (IOException e) {
                throw new IOException("cannot write " + what + " " + target + ": " + e.getMessage(), e);
            }
            created = true;
            LIVE.add(temp);
            if (hook == null) {
                hook = new Thread(AtomicFile::deleteLive, "lass-temporary-files");
                Runtime.getRuntime().addShutdownHook(hook);
            }
        }
    }

    /** The shutdown hook: deletes every temporary of this JVM and lets no new one be made or committed. */
    private static void deleteLive() {
        synchronized (LIVE) {
            stopping = true;
            for (Path p : LIVE) {
                try {
                    Files.deleteIfExists(p);
                } catch (IOException e) {
                    // the JVM is stopping; the next run's cleanStale gets it
                }
            }
            LIVE.clear();
        }
    }

    /** The file to write. */
    public Path temp() {
        return temp;
    }

    /** Where the file goes on {@link #commit()}. */
    public Path target() {
        return target;
    }

    /**
     * Renames the temporary file onto the target, replacing it atomically (a plain replacing move
     * on the rare file system without atomic renames: still a whole file, same folder).
     */
    public void commit() throws IOException {
        synchronized (LIVE) {
            if (stopping) {
                throw new IOException("cannot write " + what + " " + target + ": lass is stopping");
            }
            try {
                Files.move(temp, target, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(temp, target, StandardCopyOption.REPLACE_EXISTING);
            }
            committed = true;
            LIVE.remove(temp);
        }
    }

    /** Deletes the temporary file unless it was committed. */
    @Override
    public void close() {
        if (!committed) {
            synchronized (LIVE) {
                try {
                    Files.deleteIfExists(temp);
                } catch (IOException e) {
                    // nothing more to do: the temporary name starts with a dot
                }
                LIVE.remove(temp);
            }
        }
    }

    /** Writes a file atomically from {@code content}. */
    public static void write(Path target, String what, Content content) throws IOException {
        try (AtomicFile file = beside(target, what)) {
            try (OutputStream out = Files.newOutputStream(file.temp())) {
                content.writeTo(out);
            }
            file.commit();
        }
    }

    /** Writes a text file atomically (UTF-8). */
    public static void writeString(Path target, String text, String what) throws IOException {
        write(target, what, out -> out.write(text.getBytes(StandardCharsets.UTF_8)));
    }
}
