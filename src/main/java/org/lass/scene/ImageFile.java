package org.lass.scene;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.lass.io.AtomicFile;

import org.sunflow.PluginRegistry;
import org.sunflow.core.Display;

/**
 * An output image written atomically: Sunflow's bitmap writer for the target's extension writes a
 * temporary file in the target's folder when the image is complete ({@link LateFileDisplay}: no file
 * exists while the render runs) and {@link #commit()} moves it into place. {@link #close()} without a
 * commit deletes the temporary file, so a failed, interrupted or killed render leaves no partial
 * output (see {@link AtomicFile} for Ctrl-C and {@code kill -9}).
 */
public final class ImageFile implements AutoCloseable {
    private final Path target;
    private final AtomicFile file;
    private final String extension;
    private LateFileDisplay display;

    private ImageFile(Path target, AtomicFile file, String extension) {
        this.target = target;
        this.file = file;
        this.extension = extension;
    }

    /** Image formats Sunflow can write (file extensions). */
    public static List<String> formats() {
        return SunflowPlugins.names(PluginRegistry.bitmapWriterPlugins);
    }

    /**
     * Checks the target's format and folder; the temporary file is only created when the image is
     * written.
     *
     * @throws RenderOptionException for an unknown image format
     * @throws SceneException when the target is a folder, or its folder is missing or not writable
     */
    public static ImageFile create(Path target) {
        if (Files.isDirectory(target)) {
            throw new SceneException("cannot write " + target + ": it is a folder, not an image file"
                + " (name the image, e.g. " + target.resolve("out.png") + ")");
        }
        String name = target.getFileName() == null ? "" : target.getFileName().toString();
        int dot = name.lastIndexOf('.');
        String extension = dot < 0 ? "" : name.substring(dot + 1).toLowerCase(Locale.ROOT);
        List<String> formats = formats();
        if (!formats.contains(extension)) {
            throw new RenderOptionException("unknown output image format \"" + name + "\"; use one of: ."
                    + String.join(", .", formats));
        }
        Path folder = target.toAbsolutePath().getParent();
        if (!Files.isDirectory(folder)) {
            throw new SceneException("cannot write " + target + ": folder " + folder + " does not exist");
        }
        if (!Files.isWritable(folder)) {
            throw new SceneException("cannot write " + target + ": folder " + folder + " is not writable");
        }
        try {
            return new ImageFile(target, AtomicFile.reserve(target, "image", ""), extension);
        } catch (IOException e) {
            throw new SceneException(e.getMessage(), e);
        }
    }

    /** The final file. */
    public Path target() {
        return target;
    }

    /** A display writing the temporary file when the image ends (one per image file). */
    public Display display() {
        if (display == null) {
            display = new LateFileDisplay(file, extension);
        }
        return display;
    }

    /** Moves the written temporary file into place. */
    public void commit() {
        try {
            IOException failure = display == null ? null : display.failure();
            if (failure != null) {
                throw new SceneException("cannot write " + target + ": " + failure.getMessage(), failure);
            }
            if (display == null || !Files.exists(file.temp()) || Files.size(file.temp()) == 0) {
                throw new SceneException("Sunflow wrote no image data for " + target);
            }
            file.commit();
        } catch (IOException e) {
            throw new SceneException("cannot write " + target + ": " + e.getMessage(), e);
        }
    }

    /** Deletes the temporary file unless it was committed. */
    @Override
    public void close() {
        file.close();
    }
}
