package org.lass.image;

import org.lass.metrics.ErrorMetrics;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ImageIoTest {
    @TempDir
    Path folder;

    private static ImageBuffer gradient(int width, int height) {
        ImageBuffer image = ImageBuffer.displayReferred(width, height);
        for (int y = 0; y < height; y++) {
            for (int x = 0; x < width; x++) {
                image.setRgb(x, y, x / (float) (width - 1), y / (float) (height - 1), 0.5f);
            }
        }
        return image;
    }

    private long filesIn(Path dir) throws IOException {
        try (Stream<Path> files = Files.list(dir)) {
            return files.count();
        }
    }

    @Test
    void writeThenReadRoundTrips() throws IOException {
        ImageBuffer image = gradient(32, 24);
        Path png = folder.resolve("sub/dir/out.png");
        ImageIo.writePng(image.toDisplayImage(), png);
        ImageBuffer back = ImageIo.readBuffer(png);
        assertEquals(32, back.width());
        assertEquals(24, back.height());
        assertTrue(ErrorMetrics.compare(image, back).maxPixelError() <= 1.5 / 255);
        assertEquals(1, filesIn(png.getParent()), "temporary file left behind");
    }

    @Test
    void overwritesAnExistingFile() throws IOException {
        Path png = folder.resolve("out.png");
        Files.writeString(png, "old content");
        ImageIo.writePng(new BufferedImage(3, 2, BufferedImage.TYPE_INT_RGB), png);
        BufferedImage read = ImageIo.readImage(png);
        assertEquals(3, read.getWidth());
        assertEquals(1, filesIn(folder));
    }

    @Test
    void missingFileNamesThePath() {
        Path missing = folder.resolve("nothing-here.png");
        IOException e = assertThrows(IOException.class, () -> ImageIo.readBuffer(missing));
        assertTrue(e.getMessage().contains(missing.toString()), e.getMessage());
        assertTrue(e.getMessage().contains("not found"), e.getMessage());
    }

    @Test
    void corruptFilesNameThePath() throws IOException {
        Path garbage = folder.resolve("garbage.png");
        Files.writeString(garbage, "this is not an image at all");
        IOException e = assertThrows(IOException.class, () -> ImageIo.readBuffer(garbage));
        assertTrue(e.getMessage().contains(garbage.toString()), e.getMessage());

        Path good = folder.resolve("good.png");
        ImageIo.writePng(gradient(16, 16).toDisplayImage(), good);
        byte[] bytes = Files.readAllBytes(good);
        Path truncated = folder.resolve("truncated.png");
        Files.write(truncated, Arrays.copyOf(bytes, bytes.length / 2));
        e = assertThrows(IOException.class, () -> ImageIo.readBuffer(truncated));
        assertTrue(e.getMessage().contains(truncated.toString()), e.getMessage());
    }

    @Test
    void unwritableTargetNamesThePath() throws IOException {
        Path blocker = folder.resolve("a-file");
        Files.writeString(blocker, "x");
        Path target = blocker.resolve("out.png"); // parent is a regular file
        IOException e = assertThrows(IOException.class,
                () -> ImageIo.writePng(new BufferedImage(1, 1, BufferedImage.TYPE_INT_RGB), target));
        assertTrue(e.getMessage().contains(target.toString()), e.getMessage());
    }
}
