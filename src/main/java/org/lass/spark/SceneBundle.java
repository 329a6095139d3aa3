package org.lass.spark;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.Serializable;
import java.io.UncheckedIOException;
import java.nio.file.FileVisitResult;
import java.nio.file.Files;
import java.nio.file.LinkOption;
import java.nio.file.Path;
import java.nio.file.SimpleFileVisitor;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.BasicFileAttributes;
import java.security.MessageDigest;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.zip.ZipEntry;
import java.util.zip.ZipInputStream;
import java.util.zip.ZipOutputStream;

import org.lass.io.Sha256;
import org.lass.scene.SceneException;

/**
 * A scene's folder packed for the executors: every regular file under the folder of the scene
 * file (so includes and textures given relative to it arrive), as one zip, with the scene's path
 * inside it. Bounded on both sides: the driver refuses a folder that is too large, an executor
 * unpacks only plain relative names, within the same bounds, once per JVM and bundle.
 */
public final class SceneBundle implements Serializable {
    private static final long serialVersionUID = 1L;
    /** Most bytes of files shipped with a scene. */
    public static final long MAX_BYTES = 512L << 20;
    /** Most files shipped with a scene. */
    public static final int MAX_FILES = 20_000;
    /** Folder depth searched below the scene's folder. */
    public static final int MAX_DEPTH = 8;

    private static final Map<String, Path> UNPACKED = new ConcurrentHashMap<>();

    private final byte[] zip;
    private final String scenePath;
    private final String hash;
    private final int files;

    private SceneBundle(byte[] zip, String scenePath, String hash, int files) {
        this.zip = zip;
        this.scenePath = scenePath;
        this.hash = hash;
        this.files = files;
    }

    /** Packs the folder of {@code sceneFile}; a folder beyond the bounds is a {@link SceneException}. */
    public static SceneBundle of(Path sceneFile) {
        Path folder = sceneFile.toAbsolutePath().normalize().getParent();
        List<Path> found = new ArrayList<>();
        long[] bytes = {0};
        try {
            Files.walkFileTree(folder, java.util.Set.of(), MAX_DEPTH, new SimpleFileVisitor<>() {
                @Override
                public FileVisitResult visitFile(Path file, BasicFileAttributes attributes) {
                    if (attributes.isRegularFile() && !file.getFileName().toString().startsWith(".")) {
                        found.add(file);
                        bytes[0] += attributes.size();
                        if (found.size() > MAX_FILES || bytes[0] > MAX_BYTES) {
                            throw new SceneException("the scene folder " + folder + " is too large to ship with the job"
                                + " (more than " + MAX_FILES + " files or " + (MAX_BYTES >> 20) + " MB); put the scene"
                                + " in a folder of its own, or use --shared-fs");
                        }
                    }
                    return FileVisitResult.CONTINUE;
                }

                @Override
                public FileVisitResult preVisitDirectory(Path dir, BasicFileAttributes attributes) {
                    return dir.equals(folder) || !dir.getFileName().toString().startsWith(".")
                        ? FileVisitResult.CONTINUE : FileVisitResult.SKIP_SUBTREE;
                }

                @Override
                public FileVisitResult visitFileFailed(Path file, IOException e) {
                    return FileVisitResult.CONTINUE;
                }
            });
            found.sort(null);
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            MessageDigest digest = Sha256.digest();
            try (ZipOutputStream zip = new ZipOutputStream(out)) {
                for (Path file : found) {
                    String name = folder.relativize(file).toString().replace('\\', '/');
                    byte[] content;
                    try {
                        content = Files.readAllBytes(file);
                    } catch (IOException e) {
                        continue; // unreadable here: the scene load names it if the scene needs it
                    }
                    ZipEntry entry = new ZipEntry(name);
                    entry.setTime(0);
                    zip.putNextEntry(entry);
                    zip.write(content);
                    zip.closeEntry();
                    digest.update(name.getBytes(java.nio.charset.StandardCharsets.UTF_8));
                    digest.update(content);
                }
            }
            String scene = folder.relativize(sceneFile.toAbsolutePath().normalize()).toString().replace('\\', '/');
            return new SceneBundle(out.toByteArray(), scene, Sha256.hex(digest), found.size());
        } catch (IOException e) {
            throw new SceneException("cannot pack the scene folder " + folder + ": " + e.getMessage(), e);
        }
    }

    /** Bytes shipped (the zip). */
    public long size() {
        return zip.length;
    }

    /** Files shipped. */
    public int files() {
        return files;
    }

    /** The scene file's path inside the bundle. */
    public String scenePath() {
        return scenePath;
    }

    /** The scene file in this JVM's unpacked copy, unpacked on first use (thread-safe). */
    public Path sceneFile() {
        Path root = UNPACKED.computeIfAbsent(hash, h -> unpack());
        return root.resolve(scenePath);
    }

    /** The folder of the unpacked copy (for mapping paths in messages back to the driver's). */
    public Path unpackedFolder() {
        sceneFile();
        return UNPACKED.get(hash);
    }

    private Path unpack() {
        try {
            Path root = Files.createTempDirectory("lass-scene-");
            Runtime.getRuntime().addShutdownHook(new Thread(() -> deleteTree(root)));
            long total = 0;
            int count = 0;
            try (ZipInputStream in = new ZipInputStream(new ByteArrayInputStream(zip))) {
                for (ZipEntry entry; (entry = in.getNextEntry()) != null; ) {
                    String name = entry.getName();
                    Path target = root.resolve(name).normalize();
                    if (entry.isDirectory() || name.startsWith("/") || name.contains("\\") || !target.startsWith(root)
                        || ++count > MAX_FILES) {
                        throw new SceneException("bad scene bundle entry: " + name);
                    }
                    Files.createDirectories(target.getParent());
                    total += copyBounded(in, target, MAX_BYTES - total);
                }
            }
            return root;
        } catch (IOException e) {
            throw new UncheckedIOException("cannot unpack the scene on this executor: " + e.getMessage(), e);
        }
    }

    private static long copyBounded(InputStream in, Path target, long left) throws IOException {
        Path part = Files.createTempFile(target.getParent(), ".part", "");
        long written = 0;
        try (var out = Files.newOutputStream(part)) {
            byte[] buffer = new byte[1 << 16];
            for (int n; (n = in.read(buffer)) > 0; ) {
                written += n;
                if (written > left) {
                    throw new SceneException("scene bundle larger than " + (MAX_BYTES >> 20) + " MB");
                }
                out.write(buffer, 0, n);
            }
        }
        Files.move(part, target, StandardCopyOption.REPLACE_EXISTING);
        return written;
    }

    private static void deleteTree(Path root) {
        try (var paths = Files.walk(root)) {
            paths.sorted(java.util.Comparator.reverseOrder()).forEach(p -> {
                try {
                    if (!Files.isSymbolicLink(p) || Files.exists(p, LinkOption.NOFOLLOW_LINKS)) {
                        Files.deleteIfExists(p);
                    }
                } catch (IOException e) {
                    // leave it: a temporary folder
                }
            });
        } catch (IOException | UncheckedIOException e) {
            // nothing to clean
        }
    }
}
