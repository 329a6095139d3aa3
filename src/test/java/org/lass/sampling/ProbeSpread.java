package org.lass.sampling;

import java.nio.file.Path;
import java.util.Locale;
import org.lass.image.ImageBuffer;
import org.lass.learning.QualityTarget;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.Renderer;
import org.lass.scene.SceneLoader;

/**
 * A study, not a test: how far the probes' estimate of one image's PSNR falls from the truth over
 * other draws of the same pixels and points (salts). Sunflow's rule at a contrast scale renders
 * the whole image once per salt with the probes on; the truth is the 8-bit PSNR against full depth.
 *
 * <pre>java -cp target/test-classes:target/classes:$(cat target/classpath.txt) org.lass.sampling.ProbeSpread
 *     SCENE WIDTH HEIGHT SCALE RATE POINTS SALTS</pre>
 * (POINTS 0: every filled point; the scene's own aa and filter.)
 */
public final class ProbeSpread {
    private ProbeSpread() {
    }

    public static void main(String[] args) {
        LoadedScene scene = SceneLoader.load(Path.of(args[0]));
        int w = Integer.parseInt(args[1]);
        int h = Integer.parseInt(args[2]);
        double scale = Double.parseDouble(args[3]);
        double rate = Double.parseDouble(args[4]);
        int points = Integer.parseInt(args[5]);
        int salts = Integer.parseInt(args[6]);
        ImageBuffer full = render(scene, new RenderSession("full", s -> new FullPolicy()), w, h);
        double truth = Double.NaN;
        double sum = 0;
        double sumSquares = 0;
        int held = 0;
        for (int k = 0; k < salts; k++) {
            QualityProbes probes = new QualityProbes(rate, points, QualityProbes.SALT + k);
            ImageBuffer image = render(scene, new RenderSession("contrast", ContrastPolicy.scaled(scale)).probing(probes), w, h);
            truth = QualityProbesTest.psnr8(image, full);
            QualityProbes.Estimate e = QualityProbes.estimate(probes.totals(), QualityTarget.CONFIDENCE);
            double off = e.psnr() - truth;
            sum += off;
            sumSquares += off * off;
            held += e.lowerPsnr() <= truth && truth <= e.upperPsnr() ? 1 : 0;
            System.out.printf(Locale.ROOT, "salt %d: estimate %.2f (%.2f to %.2f) for %.2f%n", k, e.psnr(), e.lowerPsnr(),
                e.upperPsnr(), truth);
        }
        double mean = sum / salts;
        System.out.printf(Locale.ROOT, "%s %dx%d, rule x%.3g, rate %.3g, %d points: truth %.2f; estimate minus truth"
            + " %+.2f mean, %.2f sd; interval held %d of %d%n", args[0], w, h, scale, rate, points, truth, mean,
            Math.sqrt(Math.max(0, sumSquares / salts - mean * mean)), held, salts);
    }

    private static ImageBuffer render(LoadedScene scene, RenderSession session, int w, int h) {
        LassSampler.register();
        session.register();
        try {
            scene.apply(new RenderOptions().resolution(w, h).threads(2).sampler(LassSampler.NAME)
                .parameter(RenderSession.OPTION, session.id()));
            CapturingDisplay display = new CapturingDisplay();
            Renderer.render(scene, display);
            return display.toLinearImage();
        } finally {
            session.unregister();
        }
    }
}
