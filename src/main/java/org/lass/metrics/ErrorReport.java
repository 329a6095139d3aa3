package org.lass.metrics;

import java.util.Locale;

/**
 * Error of a render against its reference, over display-referred RGB in [0, 1].
 *
 * @param rmse root mean squared error over all pixels and channels, in [0, 1]
 * @param psnr peak signal-to-noise ratio in dB with peak 1, {@code 20 log10(1 / rmse)};
 *     positive infinity when the images are identical
 * @param maxPixelError the largest per-pixel summed absolute RGB difference, in [0, 3]
 * @param visibleErrorPixels pixels whose summed absolute RGB difference exceeds
 *     {@link ErrorMetrics#VISIBLE_ERROR_THRESHOLD}
 * @param pixels pixels compared
 * @param nonFinitePixels pixels with a non-finite channel in either image (they are compared
 *     at their mapped display values)
 */
public record ErrorReport(double rmse, double psnr, double maxPixelError, long visibleErrorPixels,
        long pixels, long nonFinitePixels) {

    /** The share of pixels with a visible error, in [0, 1]. */
    public double visibleErrorFraction() {
        return pixels == 0 ? 0 : (double) visibleErrorPixels / pixels;
    }

    /** The PSNR as text: two decimals, or "inf" for identical images. */
    public String psnrText() {
        return Double.isInfinite(psnr) ? "inf" : String.format(Locale.ROOT, "%.2f", psnr);
    }

    /** One aligned block of text, a line per figure, for the CLI summary. */
    public String format() {
        return String.join(System.lineSeparator(),
                line("RMSE", String.format(Locale.ROOT, "%.6f", rmse)),
                line("PSNR", psnrText() + " dB"),
                line("largest pixel error", String.format(Locale.ROOT,
                        "%.4f (summed |RGB difference|, at most 3)", maxPixelError)),
                line("visible errors", String.format(Locale.ROOT,
                        "%d of %d pixels (%.2f%%, summed error > %s)", visibleErrorPixels, pixels,
                        100 * visibleErrorFraction(), ErrorMetrics.VISIBLE_ERROR_THRESHOLD)),
                line("non-finite pixels", Long.toString(nonFinitePixels)));
    }

    private static String line(String name, String value) {
        return String.format(Locale.ROOT, "%-21s %s", name, value);
    }
}
