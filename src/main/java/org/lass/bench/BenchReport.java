package org.lass.bench;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/** The bench's README.md: settings, the table of all points, and the comparisons that matter. */
final class BenchReport {
    private BenchReport() {
    }

    static String markdown(BenchRunner.Config c, List<BenchRow> rows, Map<String, String> notes) {
        StringBuilder md = new StringBuilder();
        md.append("# Speed against error: ").append(c.scene.getFileName()).append("\n\n");
        md.append(String.format(Locale.ROOT, "Scene `%s` at %dx%d, `aa %d %d`, filter `%s`, %s threads. "
                + "Reference: lass's full-depth render (equal to Sunflow's `aa %d %d`). Errors over display-referred RGB; "
                + "visible = pixels whose summed absolute RGB error exceeds 0.1. Wall times are medians of %d alternated "
                + "renders in this one run; \"replayed\" rows have sample counts and errors from the recorded full-depth "
                + "pass (exact) and no wall time.%n%n",
            c.scene, c.width, c.height, c.aaMin, c.aaMax, c.filter, c.threads == 0 ? "all" : c.threads, c.aaMax, c.aaMax,
            c.repeats));
        md.append("![speed against error](speed-vs-error.png)\n\n");
        for (Map.Entry<String, String> n : notes.entrySet()) {
            md.append("- ").append(n.getKey()).append(": ").append(n.getValue()).append('\n');
        }
        md.append('\n');
        md.append(comparison(rows));
        md.append("\n## All points\n\n");
        md.append("| method | settings | source | samples/px | rays | wall s | train s | policy share | PSNR dB | RMSE | visible px | model |\n");
        md.append("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
        for (BenchRow r : rows) {
            md.append(String.format(Locale.ROOT, "| %s | %s | %s | %.3f | %s | %s | %s | %s | %s | %.5f | %d | %s |%n",
                r.method(), r.settings(), r.source(), r.primarySamplesPerPixel(), fmt(r.totalRays(), "%.3g"),
                fmt(r.wallSeconds(), "%.2f"), fmt(r.trainingSeconds(), "%.1f"), pct(r.policyShare()),
                psnr(r.psnr()), r.rmse(), r.visibleErrorPixels(), r.modelSize()));
        }
        return md.toString();
    }

    /** Samples and time each method needs at the PSNR of Sunflow's contrast 0.1, from its Pareto front. */
    static String comparison(List<BenchRow> rows) {
        BenchRow contrast = null;
        for (BenchRow r : rows) {
            if (r.isSunflowDefault()) {
                contrast = r;
            }
        }
        if (contrast == null) {
            return "";
        }
        Map<String, List<BenchRow>> families = new LinkedHashMap<>();
        for (BenchRow r : rows) {
            families.computeIfAbsent(r.method(), k -> new ArrayList<>()).add(r);
        }
        StringBuilder md = new StringBuilder();
        md.append(String.format(Locale.ROOT, "## At the PSNR of Sunflow's contrast 0.1 (%.2f dB, %.3f samples/px, %.2f s)%n%n",
            contrast.psnr(), contrast.primarySamplesPerPixel(), contrast.wallSeconds()));
        md.append("Samples per pixel each method needs to reach that PSNR, interpolated along its Pareto front, as a ratio "
            + "to Sunflow's contrast rule (below 1 is better).\n\n");
        md.append("| method | samples/px at that PSNR | ratio to contrast |\n|---|---:|---:|\n");
        double target = contrast.psnr();
        for (Map.Entry<String, List<BenchRow>> e : families.entrySet()) {
            List<BenchRow> front = Pareto.front(e.getValue(), BenchRow::primarySamplesPerPixel, BenchRow::psnr);
            double spp = Pareto.costAt(front, BenchRow::primarySamplesPerPixel, BenchRow::psnr, target);
            md.append(String.format(Locale.ROOT, "| %s | %s | %s |%n", e.getKey(), fmt(spp, "%.3f"),
                Double.isFinite(spp) ? String.format(Locale.ROOT, "%.3f", spp / contrast.primarySamplesPerPixel()) : "n/a"));
        }
        return md.toString();
    }

    private static String fmt(double v, String f) {
        return Double.isFinite(v) ? String.format(Locale.ROOT, f, v) : "";
    }

    private static String pct(double v) {
        return Double.isFinite(v) ? String.format(Locale.ROOT, "%.2f%%", 100 * v) : "";
    }

    private static String psnr(double v) {
        return Double.isInfinite(v) ? "inf" : String.format(Locale.ROOT, "%.2f", v);
    }
}
