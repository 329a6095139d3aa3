package org.lass.hard;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;

/**
 * Generates {@code scenes/hard/textures/fine_checker.png}: a black-and-white checkerboard of
 * one-texel squares, {@value #SIZE} texels a side. Mapped onto the moiré scene's floor, a square is
 * far smaller than a pixel, so any regular sampling aliases. Run {@link #main} to rewrite the file;
 * {@code HardScenesTest} checks the committed file equals what this generates.
 */
public final class FineCheckerTexture {
    /** Texels a side. */
    static final int SIZE = 256;
    /** Texels a square side. */
    static final int SQUARE = 1;

    private FineCheckerTexture() {
    }

    static BufferedImage generate() {
        BufferedImage image = new BufferedImage(SIZE, SIZE, BufferedImage.TYPE_INT_RGB);
        for (int y = 0; y < SIZE; y++) {
            for (int x = 0; x < SIZE; x++) {
                boolean white = ((x / SQUARE) + (y / SQUARE)) % 2 == 0;
                image.setRGB(x, y, white ? 0xf0f0f0 : 0x101010);
            }
        }
        return image;
    }

    static Path file(Path project) {
        return project.resolve("scenes/hard/textures/fine_checker.png");
    }

    /** Writes the texture into the project given as the first argument (default: the working folder). */
    public static void main(String[] args) throws IOException {
        Path target = file(Path.of(args.length > 0 ? args[0] : "."));
        Files.createDirectories(target.getParent());
        Path temporary = Files.createTempFile(target.getParent(), ".fine_checker.", ".png");
        ImageIO.write(generate(), "png", temporary.toFile());
        Files.move(temporary, target, java.nio.file.StandardCopyOption.REPLACE_EXISTING,
            java.nio.file.StandardCopyOption.ATOMIC_MOVE);
    }
}
