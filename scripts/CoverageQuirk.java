import java.io.PrintStream;
import java.nio.file.Path;
import java.util.Locale;

import org.lass.image.ImageBuffer;
import org.lass.metrics.ErrorMetrics;
import org.lass.metrics.ErrorReport;
import org.lass.render.ImageSettings;
import org.lass.render.Io;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.render.Rendered;
import org.lass.sampling.Policies;
import org.lass.sampling.RenderSession;

/**
 * Is Sunflow's coverage quirk (a filled point that is traced later keeps its filled coverage and
 * adds its hits: (1 + hits) / N at image samples N) what makes its contrast rule's PSNR fall when
 * it refines more? For one scene, size and samples setting it renders lass's full depth (the
 * reference), Sunflow's own sampler at each contrast, lass's contrast policy with Sunflow's
 * coverage (must equal stock) and the same policy with each traced point's own coverage (same
 * decisions, no quirk). Per render: primary samples per pixel, PSNR of the written image (colour
 * over coverage, display-referred) against the reference, the pixels whose coverage is above 1 or
 * below 1 (and the reference's), and the share of the squared error in the pixels above 1.
 * Run (from the lass folder, after ./lass --help has built it):
 *   java -cp "$(cat target/classpath.txt):target/lass-0.1.0-SNAPSHOT.jar" scripts/CoverageQuirk.java \
 *       SCENE W H SAMPLES CONTRAST...
 * (docs/robustness.md, "Sunflow's rule front at several rays per sample").
 */
public class CoverageQuirk {
    static final float EPS = 1e-4f;

    public static void main(String[] args) {
        Locale.setDefault(Locale.ROOT);
        if (args.length < 5) {
            System.err.println("usage: CoverageQuirk SCENE W H SAMPLES CONTRAST...");
            System.exit(2);
        }
        Path scene = Path.of(args[0]);
        int w = Integer.parseInt(args[1]);
        int h = Integer.parseInt(args[2]);
        int samples = Integer.parseInt(args[3]);
        ImageSettings image = withSamples(ImageSettings.SCENE.withResolution(w, h).withAntiAliasing(0, 2), samples);
        Rendered full = lass(scene, image, RenderSession.builtIn(Policies.FULL, null));
        ImageBuffer ref = written(full);
        System.out.printf("%s %dx%d samples %d, aa 0 2; reference lass full: %.3f spp, coverage above 1 in %d"
            + " pixels, below 1 in %d%n", scene, w, h, samples, spp(full), above(ref), below(ref));
        System.out.println("| contrast | render | spp | PSNR | pixels cov>1 | cov<1 | max cov | share of sq. error in cov>1 |");
        System.out.println("|---|---|---|---|---|---|---|---|");
        for (int i = 4; i < args.length; i++) {
            float c = Float.parseFloat(args[i]);
            ImageSettings at = image.withContrast(c);
            Rendered stock = render(RenderJob.of(scene).withImage(at.withSampler("bucket")));
            Rendered quirk = lass(scene, at, RenderSession.builtIn(Policies.CONTRAST, null));
            Rendered own = lass(scene, at, new RenderSession("contrast, own coverage", Policies.CONTRAST.factory(null)));
            row(c, "Sunflow bucket", stock, ref);
            row(c, "lass contrast, Sunflow's coverage", quirk, ref);
            System.out.printf("| %s | (lass with quirk against stock: PSNR %.2f dB) | | | | | | |%n", args[i],
                ErrorMetrics.compare(quirk.image().toWrittenImage(), stock.image().toWrittenImage()).psnr());
            row(c, "lass contrast, own coverage", own, ref);
        }
    }

    static Rendered lass(Path scene, ImageSettings image, RenderSession session) {
        return render(RenderJob.of(scene).withImage(image).withPolicy(new PolicyChoice.Prepared(session)));
    }

    static Rendered render(RenderJob job) {
        PrintStream quiet = new PrintStream(PrintStream.nullOutputStream());
        return job.renderOne(new Io(quiet, quiet));
    }

    /** The colours as written (divided by coverage), with the coverage as alpha: what lass measures. */
    static ImageBuffer written(Rendered r) {
        return r.image().toWrittenLinearImage();
    }

    /** Primary samples (rays) per pixel: the grid's for lass's sampler, Sunflow's eye rays for its own. */
    static double spp(Rendered r) {
        return r.render().lass() != null ? r.render().lass().gridSamplesPerPixel()
            : r.render().samples().primarySamplesPerPixel();
    }

    static void row(float c, String what, Rendered run, ImageBuffer ref) {
        ImageBuffer img = written(run);
        ErrorReport e = ErrorMetrics.compare(img, ref);
        float[] a = img.displayPixels();
        float[] b = ref.displayPixels();
        double all = 0;
        double over = 0;
        float maxCoverage = 0;
        for (int y = 0, p = 0; y < img.height(); y++) {
            for (int x = 0; x < img.width(); x++, p++) {
                double s = 0;
                for (int k = 0; k < 3; k++) {
                    double d = (double) a[3 * p + k] - b[3 * p + k];
                    s += d * d;
                }
                all += s;
                if (img.alpha(x, y) > 1 + EPS) {
                    over += s;
                }
                maxCoverage = Math.max(maxCoverage, img.alpha(x, y));
            }
        }
        System.out.printf("| %s | %s | %.3f | %.2f dB | %d | %d | %.4f | %.3f |%n", c, what, spp(run),
            e.psnr(), above(img), below(img), maxCoverage, all > 0 ? over / all : 0);
    }

    static int above(ImageBuffer img) {
        int n = 0;
        for (int y = 0; y < img.height(); y++) {
            for (int x = 0; x < img.width(); x++) {
                n += img.alpha(x, y) > 1 + EPS ? 1 : 0;
            }
        }
        return n;
    }

    static int below(ImageBuffer img) {
        int n = 0;
        for (int y = 0; y < img.height(); y++) {
            for (int x = 0; x < img.width(); x++) {
                n += img.alpha(x, y) < 1 - EPS ? 1 : 0;
            }
        }
        return n;
    }

    static ImageSettings withSamples(ImageSettings s, int samples) {
        return new ImageSettings(s.width(), s.height(), s.aaMin(), s.aaMax(), s.threads(), s.sampler(), s.filter(),
            s.contrast(), samples, s.bucketSize(), s.bucketOrder(), s.lowPriority(), s.showAntiAliasing(),
            s.noGlobalIllumination(), s.noCaustics(), s.pathGiSamples(), s.quickShader(), s.quickAmbientOcclusion(),
            s.verbosity(), s.progress(), s.buildOnly());
    }
}
