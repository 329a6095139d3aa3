package org.lass.gui;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

/** A small scene of this test suite's own (two spheres over a plane), written as a .sc file. */
final class GuiTestScenes {
    private GuiTestScenes() {
    }

    /** Writes {@code spheres.sc} into {@code folder} at the given size and aa depths; returns its path. */
    static Path spheres(Path folder, int width, int height, int aaMin, int aaMax) throws IOException {
        String text = String.format(Locale.ROOT, """
                image {
                  resolution %d %d
                  aa %d %d
                  filter box
                }
                camera {
                  type pinhole
                  eye 0 -6 2.2
                  target 0 0 0.6
                  up 0 0 1
                  fov 40
                  aspect %f
                }
                shader { name red type diffuse diff 0.8 0.2 0.15 }
                shader { name blue type diffuse diff 0.2 0.3 0.8 }
                shader { name floor type diffuse diff 0.7 0.7 0.65 }
                object { shader red type sphere c -0.8 0 0.7 r 0.7 }
                object { shader blue type sphere c 0.9 -0.3 0.5 r 0.5 }
                object { shader floor type plane p 0 0 0 n 0 0 1 }
                light { type point color { "sRGB nonlinear" 1 1 1 } power 120 p 2 -3 6 }
                """, width, height, aaMin, aaMax, (double) width / height);
        Path file = folder.resolve("spheres.sc");
        Files.writeString(file, text);
        return file;
    }
}
