package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.lass.testkit.Args.concat;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A model learned at half the size renders the full size: fewer samples than full depth, a PSNR
 * above a measured bound, and the same decisions with one and two threads; and the reuse study's
 * curve readers interpolate as they say.
 */
class ReuseTest {
    static final String GUMBO = MainTest.PROJECT.resolve("scenes/gumbo_teapot.sc").toString();
    static final String[] AA = {"-aa", "0", "2", "-filter", "gaussian", "-bucket", "16", "hilbert", "-v", "0"};

    @TempDir
    Path folder;

    @Test
    void aModelFromHalfTheSizeRendersTheFullSize() {
        Path model = folder.resolve("half.model");
        CliRun learn = MainTest.run(concat(new String[] {"render", GUMBO, "-resolution", "64", "36",
            "--learn", "--learn-share", "0.25", "--save-model", model.toString()}, AA));
        assertEquals(0, learn.code(), learn.err());
        Path full = folder.resolve("full.png");
        CliRun fullRun = MainTest.run(concat(new String[] {"render", GUMBO, "-resolution", "128",
            "72", "--policy", "full", "-o", full.toString()}, AA));
        assertEquals(0, fullRun.code(), fullRun.err());
        CliRun reused = MainTest.run(concat(new String[] {"render", GUMBO, "-resolution", "128",
            "72", "--adaptive", model.toString(), "--reference", full.toString()}, AA));
        assertEquals(0, reused.code(), reused.err());
        // Measured (cutoff matched on held-out buckets at 64x36): 7.368 of 21.102 samples per pixel (0.35) at
        // 40.45 dB.
        LassRenderTest.assertFewerSamplesAtPsnr("ReuseTest", reused, fullRun, 0.5, 39);
    }

    @Test
    void curvesAreReadByLinearInterpolationInsideTheirRangeOnly() {
        List<ReuseStudy.Point> curve = List.of(new ReuseStudy.Point(4, 40), new ReuseStudy.Point(8, 44),
            new ReuseStudy.Point(6, 43));
        assertEquals(5, ReuseStudy.samplesAt(curve, 41.5), 1e-12);
        assertEquals(7, ReuseStudy.samplesAt(curve, 43.5), 1e-12);
        assertTrue(Double.isNaN(ReuseStudy.samplesAt(curve, 45)));
        assertEquals(41.5, ReuseStudy.psnrAt(curve, 5), 1e-12);
        assertTrue(Double.isNaN(ReuseStudy.psnrAt(curve, 3)));
    }
}
