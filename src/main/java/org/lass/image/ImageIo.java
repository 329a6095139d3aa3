package org.lass.image;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.lass.io.AtomicFile;

/** Reading and atomically writing PNG images, with errors that name the file. */
public final class ImageIo {
    private ImageIo() {
    }

    /**
     * Writes a PNG atomically: into a temporary file in the target's folder (created if
     * missing), then moved over the target, so readers never see a half-written image.
     *
     * @throws IOException naming the path when the image cannot be written
     */
    public static void writePng(BufferedImage image, Path target) throws IOException {
        Path absolute = target.toAbsolutePath();
        try {
            Files.createDirectories(absolute.getParent());
            AtomicFile.write(absolute, "image", out -> {
                if (!ImageIO.write(image, "png", out)) {
                    throw new IOException("no PNG writer for image type " + image.getType());
                }
            });
        } catch (IOException | RuntimeException e) {
            throw new IOException("cannot write image " + target + ": " + describe(e), e);
        }
    }

    /**
     * Reads an image file (PNG, or any other format Java reads) as an 8-bit image.
     *
     * @throws IOException naming the path when the file is missing, unreadable or not an image
     */
    public static BufferedImage readImage(Path path) throws IOException {
        int[] size = size(path);
        if (size != null && 8L * size[0] * size[1] > Runtime.getRuntime().maxMemory() / 2) {
            throw new IOException("cannot read image " + path + ": its header says " + size[0] + "x" + size[1]
                    + " pixels, too large for this heap");
        }
        BufferedImage image;
        try (InputStream in = Files.newInputStream(path)) {
            image = ImageIO.read(in);
        } catch (NoSuchFileException e) {
            throw new IOException("image file not found: " + path, e);
        } catch (IOException | RuntimeException e) {
            throw new IOException("cannot read image " + path + ": corrupt or unreadable ("
                    + describe(e) + ")", e);
        }
        if (image == null) {
            throw new IOException("cannot read image " + path + ": not a PNG or other known format");
        }
        return image;
    }

    /**
     * Width and height from the image file's header, without decoding the pixels; null when no
     * reader knows the format or the header does not read.
     */
    public static int[] size(Path path) {
        try (javax.imageio.stream.ImageInputStream in = ImageIO.createImageInputStream(path.toFile())) {
            if (in == null) {
                return null;
            }
            java.util.Iterator<javax.imageio.ImageReader> readers = ImageIO.getImageReaders(in);
            if (!readers.hasNext()) {
                return null;
            }
            javax.imageio.ImageReader reader = readers.next();
            try {
                reader.setInput(in, true, true);
                return new int[] {reader.getWidth(0), reader.getHeight(0)};
            } finally {
                reader.dispose();
            }
        } catch (IOException | RuntimeException e) {
            return null;
        }
    }

    /**
     * Reads an image file into a display-referred {@link ImageBuffer} (values / 255).
     *
     * @throws IOException naming the path when the file is missing, unreadable or not an image
     */
    public static ImageBuffer readBuffer(Path path) throws IOException {
        return ImageBuffer.fromDisplayImage(readImage(path));
    }

    /** The exception's type and message (file-system exceptions often carry only a path). */
    private static String describe(Exception e) {
        String message = e.getMessage();
        String type = e.getClass().getSimpleName();
        return message == null ? type : type + " " + message;
    }
}
