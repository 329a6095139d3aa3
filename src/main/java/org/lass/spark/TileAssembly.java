package org.lass.spark;

import java.util.List;

import org.lass.scene.CapturingDisplay;
import org.lass.scene.ImageFile;
import org.lass.scene.SceneSettings;
import org.sunflow.image.Color;

/** Assembles a frame on the driver: the tasks' tiles replayed into the display that writes the image. */
final class TileAssembly {
    private TileAssembly() {
    }

    /** Replays the tasks' buckets into a display that writes the image; every pixel must arrive once. */
    static void assemble(List<TileResult> results, SceneSettings s, ImageFile output) {
        CapturingDisplay display = new CapturingDisplay(output.display());
        display.imageBegin(s.width(), s.height(), s.bucketSize());
        boolean[] covered = new boolean[s.width() * s.height()];
        long pixels = 0;
        for (TileResult result : results) {
            for (Tile t : result.tiles()) {
                Color[] colours = new Color[t.width() * t.height()];
                for (int i = 0; i < colours.length; i++) {
                    colours[i] = new Color(t.rgb()[3 * i], t.rgb()[3 * i + 1], t.rgb()[3 * i + 2]);
                }
                for (int y = 0; y < t.height(); y++) {
                    for (int x = 0; x < t.width(); x++) {
                        int p = t.x() + x + (t.y() + y) * s.width();
                        if (covered[p]) {
                            throw new SparkFailure("pixel " + (t.x() + x) + "," + (t.y() + y) + " came back twice", null);
                        }
                        covered[p] = true;
                        pixels++;
                    }
                }
                display.imagePrepare(t.x(), t.y(), t.width(), t.height(), result.task());
                display.imageUpdate(t.x(), t.y(), t.width(), t.height(), colours, t.alpha());
            }
        }
        if (pixels != covered.length) {
            throw new SparkFailure("the tasks returned " + pixels + " of " + covered.length + " pixels", null);
        }
        display.imageEnd();
    }
}
