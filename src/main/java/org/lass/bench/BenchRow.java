package org.lass.bench;

/**
 * One point of the speed-against-error comparison. Wall time, rays and model time are known only
 * for rendered points; replayed points (copied from the recorded full-depth pass) have NaN there.
 * A replayed point of a scene with an order-dependent shading cache (irradiance cache) is marked
 * {@code inexact}: its samples come from the full-depth pass's order, not its own.
 */
public record BenchRow(String method, String settings, boolean rendered, double primarySamplesPerPixel,
                       double totalRays, double wallSeconds, double trainingSeconds, double policyShare,
                       double rmse, double psnr, long visibleErrorPixels, String modelSize,
                       double pairedStockSeconds, boolean inexact) {

    /** An exact row. */
    public BenchRow(String method, String settings, boolean rendered, double primarySamplesPerPixel,
                    double totalRays, double wallSeconds, double trainingSeconds, double policyShare,
                    double rmse, double psnr, long visibleErrorPixels, String modelSize,
                    double pairedStockSeconds) {
        this(method, settings, rendered, primarySamplesPerPixel, totalRays, wallSeconds, trainingSeconds, policyShare,
            rmse, psnr, visibleErrorPixels, modelSize, pairedStockSeconds, false);
    }

    /** A row without a paired stock render. */
    public BenchRow(String method, String settings, boolean rendered, double primarySamplesPerPixel,
                    double totalRays, double wallSeconds, double trainingSeconds, double policyShare,
                    double rmse, double psnr, long visibleErrorPixels, String modelSize) {
        this(method, settings, rendered, primarySamplesPerPixel, totalRays, wallSeconds, trainingSeconds, policyShare,
            rmse, psnr, visibleErrorPixels, modelSize, Double.NaN);
    }

    public static final String CSV_HEADER = "method,settings,source,primary_samples_per_pixel,total_rays,"
        + "wall_seconds,training_seconds,policy_share,rmse,psnr,visible_error_pixels,model_size,paired_stock_seconds";

    /** Whether this is Sunflow's own sampler at its default contrast 0.1, the point others are compared with. */
    public boolean isSunflowDefault() {
        return isSunflowDefault(method, settings);
    }

    static boolean isSunflowDefault(String method, String settings) {
        return "sunflow-contrast".equals(method) && settings.endsWith("contrast 0.1");
    }

    /** The number after the settings' first word: a learned row's cutoff or threshold ("cutoff 0.5 (timed)": 0.5). */
    double cut() {
        String number = settings.substring(settings.indexOf(' ') + 1).split(" ")[0];
        return Double.parseDouble(number);
    }

    public String source() {
        return rendered ? "rendered" : inexact ? "replayed-inexact" : "replayed";
    }

    public String toCsv() {
        return String.join(",", csv(method), csv(settings), source(), num(primarySamplesPerPixel), num(totalRays),
            num(wallSeconds), num(trainingSeconds), num(policyShare), num(rmse), num(psnr),
            Long.toString(visibleErrorPixels), csv(modelSize), num(pairedStockSeconds));
    }

    static String num(double v) {
        if (Double.isNaN(v)) {
            return "";
        }
        if (Double.isInfinite(v)) {
            return v > 0 ? "inf" : "-inf";
        }
        return String.format(java.util.Locale.ROOT, "%.6g", v);
    }

    private static String csv(String s) {
        if (s == null) {
            return "";
        }
        if (s.contains(",") || s.contains("\"")) {
            return "\"" + s.replace("\"", "\"\"") + "\"";
        }
        return s;
    }
}
