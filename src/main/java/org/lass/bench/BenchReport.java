package org.lass.bench;

import java.io.IOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.lass.io.AtomicFile;

/**
 * What the bench writes: results.csv (every row), speed-vs-error.png, and README.md (settings,
 * notes, the comparisons that matter and the table of all points).
 */
final class BenchReport {
    private BenchReport() {
    }

    /** Writes the three files into the out folder. */
    static void write(BenchRunner.Config config, List<BenchRow> rows, Map<String, String> notes) throws IOException {
        StringBuilder csv = new StringBuilder(BenchRow.CSV_HEADER).append('\n');
        for (BenchRow r : rows) {
            csv.append(r.toCsv()).append('\n');
        }
        AtomicFile.writeString(config.out.resolve("results.csv"), csv.toString(), "results");
        SpeedErrorChart.write(rows, config.scene.getFileName().toString(), config.out.resolve("speed-vs-error.png"));
        AtomicFile.writeString(config.out.resolve("README.md"), markdown(config, rows, notes), "bench report");
    }

    private static String threads(Integer threads) {
        return threads == null || threads == 0 ? "all" : threads.toString();
    }

    static String markdown(BenchRunner.Config c, List<BenchRow> rows, Map<String, String> notes) {
        StringBuilder md = new StringBuilder();
        md.append("# Speed against error: ").append(c.scene.getFileName()).append("\n\n");
        md.append(String.format(Locale.ROOT, "Scene `%s` at %dx%d, `aa %d %d`, filter `%s`, %s threads. "
                + "Reference: lass's full-depth render (equal to Sunflow's `aa %d %d`). Errors over display-referred RGB "
                + "of the colours as written (divided by coverage, as Sunflow's writers store them); visible = pixels whose summed absolute RGB error exceeds 0.1. Wall times are medians of %d alternated "
                + "renders in this one run; \"replayed\" rows have sample counts and errors from the recorded full-depth "
                + "pass (exact) and no wall time.%n%n",
            c.scene, c.width(), c.height(), c.aaMin(), c.aaMax(), c.image.filter(), threads(c.image.threads()),
            c.aaMax(), c.aaMax(), c.repeats));
        md.append("![speed against error](speed-vs-error.png)\n\n");
        for (Map.Entry<String, String> n : notes.entrySet()) {
            md.append("- ").append(n.getKey()).append(": ").append(n.getValue()).append('\n');
        }
        md.append('\n');
        md.append(summary(rows));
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

    /**
     * One line per learned model: feature set, kind and weighting against the samples ratio at
     * Sunflow's contrast 0.1 PSNR, the time ratio of its timed render (the cheapest swept point
     * reaching that PSNR, rendered once, against the median of Sunflow's), the gap to the oracle
     * with the same label rule, the policy's share of render time, the worst samples ratio to the
     * contrast front over 45-60 dB, and the model's size.
     */
    static String summary(List<BenchRow> rows) {
        BenchRow contrast = null;
        for (BenchRow r : rows) {
            if (r.isSunflowDefault() && !r.settings().contains("head to head")) {
                contrast = r;
            }
        }
        if (contrast == null) {
            return "";
        }
        Map<String, List<BenchRow>> replayed = new LinkedHashMap<>();
        Map<String, BenchRow> timed = new LinkedHashMap<>();
        List<BenchRow> contrastRows = new ArrayList<>();
        for (BenchRow r : rows) {
            if (!r.rendered()) {
                replayed.computeIfAbsent(r.method(), k -> new ArrayList<>()).add(r);
            } else if (r.settings().endsWith("(timed)")) {
                timed.put(r.method(), r);
            } else if (r.method().equals("sunflow-contrast") && !r.settings().contains("head to head")) {
                contrastRows.add(r);
            }
        }
        double target = contrast.psnr();
        double oracle = Double.NaN;
        for (Map.Entry<String, List<BenchRow>> e : replayed.entrySet()) {
            if (e.getKey().startsWith("oracle")) {
                double r = ratio(e.getValue(), target, contrast.primarySamplesPerPixel());
                oracle = Double.isNaN(oracle) ? r : Math.min(oracle, r);
            }
        }
        List<BenchRow> contrastFront = Pareto.front(contrastRows, BenchRow::primarySamplesPerPixel, BenchRow::psnr);
        StringBuilder md = new StringBuilder();
        md.append(String.format(Locale.ROOT, "## Models at Sunflow's contrast 0.1 (%.2f dB, %.3f samples/px, %.2f s)%n%n",
            target, contrast.primarySamplesPerPixel(), contrast.wallSeconds()));
        md.append(String.format(Locale.ROOT, "Samples ratio: samples per pixel at that PSNR along the model's replayed"
            + " front over the contrast rule's. Time ratio: the model's cheapest swept point reaching that PSNR, rendered"
            + " once right after a Sunflow contrast 0.1 render, over that render's time. Oracle gap: samples ratio minus the best oracle's (%s). Front 45-60 dB:"
            + " the largest samples ratio to the contrast front where both reach the PSNR (at or below 1: on or below"
            + " the contrast front).%n%n", fmt(oracle, "%.3f")));
        md.append("| features | model | weighting | samples ratio | time ratio (PSNR) | oracle gap | policy share"
            + " | front 45-60 dB | model size |\n|---|---|---|---:|---:|---:|---:|---:|---|\n");
        for (Map.Entry<String, List<BenchRow>> e : replayed.entrySet()) {
            String method = e.getKey();
            if (!method.startsWith("learned ")) {
                continue;
            }
            String id = method.substring("learned ".length());
            String[] parts = id.split("-");
            String kind = parts[0];
            String weighting = parts.length > 1 ? parts[1] : "";
            String rest = parts.length > 2 ? id.substring(parts[0].length() + parts[1].length() + 2) : "";
            double ratio = ratio(e.getValue(), target, contrast.primarySamplesPerPixel());
            BenchRow t = timed.get(method);
            double stock = Double.isFinite(t == null ? Double.NaN : t.pairedStockSeconds()) ? t.pairedStockSeconds()
                : contrast.wallSeconds();
            String time = t == null ? "n/a" : String.format(Locale.ROOT, "%.3f (%.2f dB)", t.wallSeconds() / stock,
                t.psnr());
            String share = t == null ? "" : pct(t.policyShare());
            double worst = worstFrontRatio(e.getValue(), contrastFront, 45, 60);
            md.append(String.format(Locale.ROOT, "| %s | %s | %s | %s | %s | %s | %s | %s | %s |%n", rest, kind,
                weighting, fmt(ratio, "%.3f"), time, fmt(ratio - oracle, "%+.3f"), share, fmt(worst, "%.3f"),
                e.getValue().get(0).modelSize()));
        }
        return md.append('\n').toString();
    }

    private static double ratio(List<BenchRow> points, double psnr, double contrastSamples) {
        List<BenchRow> front = Pareto.front(points, BenchRow::primarySamplesPerPixel, BenchRow::psnr);
        return Pareto.costAt(front, BenchRow::primarySamplesPerPixel, BenchRow::psnr, psnr) / contrastSamples;
    }

    /** Largest ratio of this front's samples to the contrast front's at PSNRs in [lo, hi] (1 dB steps) both reach. */
    static double worstFrontRatio(List<BenchRow> points, List<BenchRow> contrastFront, double lo, double hi) {
        List<BenchRow> front = Pareto.front(points, BenchRow::primarySamplesPerPixel, BenchRow::psnr);
        double worst = Double.NaN;
        for (double p = lo; p <= hi; p += 1) {
            double mine = Pareto.costAt(front, BenchRow::primarySamplesPerPixel, BenchRow::psnr, p);
            double theirs = Pareto.costAt(contrastFront, BenchRow::primarySamplesPerPixel, BenchRow::psnr, p);
            if (Double.isFinite(mine) && Double.isFinite(theirs)) {
                double r = mine / theirs;
                worst = Double.isNaN(worst) ? r : Math.max(worst, r);
            }
        }
        return worst;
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
