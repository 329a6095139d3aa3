package org.lass.metrics;

import org.lass.image.ImageBuffer;

/**
 * Error metrics between a render and its reference, as DESIGN.md "Metrics" fixes them: over
 * display-referred RGB in [0, 1] ({@link ImageBuffer#displayRgb}), so linear renders and 8-bit
 * PNGs compare alike and non-finite values never produce NaN figures.
 */
public final class ErrorMetrics {
    /** A pixel whose summed absolute RGB difference exceeds this has a visible error. */
    public static final double VISIBLE_ERROR_THRESHOLD = 0.1;

    private ErrorMetrics() {
    }

    /**
     * Compares two images of the same size. The result is symmetric in its arguments.
     *
     * @throws IllegalArgumentException when the sizes differ
     */
    public static ErrorReport compare(ImageBuffer test, ImageBuffer reference) {
        checkSameSize(test, reference);
        float[] a = test.displayPixels();
        float[] b = reference.displayPixels();
        double sumSquared = 0;
        double maxPixelError = 0;
        long visible = 0;
        for (int i = 0; i < a.length; i += 3) {
            double dr = (double) a[i] - b[i];
            double dg = (double) a[i + 1] - b[i + 1];
            double db = (double) a[i + 2] - b[i + 2];
            sumSquared += dr * dr + dg * dg + db * db;
            double pixelError = Math.abs(dr) + Math.abs(dg) + Math.abs(db);
            maxPixelError = Math.max(maxPixelError, pixelError);
            if (pixelError > VISIBLE_ERROR_THRESHOLD) {
                visible++;
            }
        }
        long pixels = test.pixelCount();
        double rmse = Math.sqrt(sumSquared / a.length);
        double psnr = rmse == 0 ? Double.POSITIVE_INFINITY : 20 * Math.log10(1 / rmse);
        return new ErrorReport(rmse, psnr, maxPixelError, visible, pixels,
                countNonFiniteInEither(test, reference));
    }

    /**
     * The per-pixel summed absolute display-referred RGB difference, row by row (width *
     * height values in [0, 3]), e.g. for an error {@link Heatmap}.
     *
     * @throws IllegalArgumentException when the sizes differ
     */
    public static float[] perPixelError(ImageBuffer test, ImageBuffer reference) {
        checkSameSize(test, reference);
        float[] a = test.displayPixels();
        float[] b = reference.displayPixels();
        float[] error = new float[test.pixelCount()];
        for (int p = 0; p < error.length; p++) {
            int i = 3 * p;
            error[p] = (float) (Math.abs((double) a[i] - b[i])
                    + Math.abs((double) a[i + 1] - b[i + 1])
                    + Math.abs((double) a[i + 2] - b[i + 2]));
        }
        return error;
    }

    private static long countNonFiniteInEither(ImageBuffer test, ImageBuffer reference) {
        long count = 0;
        for (int y = 0; y < test.height(); y++) {
            for (int x = 0; x < test.width(); x++) {
                if (!test.isFinite(x, y) || !reference.isFinite(x, y)) {
                    count++;
                }
            }
        }
        return count;
    }

    private static void checkSameSize(ImageBuffer test, ImageBuffer reference) {
        if (test.width() != reference.width() || test.height() != reference.height()) {
            throw new IllegalArgumentException("image sizes differ: test is " + test.width() + "x"
                    + test.height() + ", reference is " + reference.width() + "x"
                    + reference.height());
        }
    }
}
