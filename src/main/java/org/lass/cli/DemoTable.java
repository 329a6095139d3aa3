package org.lass.cli;

import java.util.List;
import java.util.Locale;
import org.lass.bench.EqualPsnr;

/**
 * The demo's printed table, from its typed {@link DemoRun.Result} (nothing here measures): per method
 * the time, samples per pixel and PSNR over the whole run, lass on the rule's front at equal PSNR (the
 * ratios of samples and time), then frame by frame.
 */
final class DemoTable {
    private DemoTable() {
    }

    static String of(DemoRun.Result r) {
        DemoRun.Spec spec = r.spec();
        int n = r.frames().size();
        StringBuilder t = new StringBuilder();
        String what = spec.animated() ? DemoCommand.relative(spec.scene()) + " -anim " + spec.frames().start() + " "
            + spec.frames().end() : String.join(", ", spec.views().stream().map(DemoCommand::relative).toList())
            + " (one model, --store)";
        String image = spec.animated() ? "frame" : "view";
        t.append(String.format(Locale.ROOT, "lass demo: %s at %dx%d, aa %d %d; PSNR against each %s's full-depth"
            + " render%n%n", what, spec.image().width(), spec.image().height(), spec.image().aaMin(), spec.image().aaMax(),
            image));
        String unit = n == 1 ? "" : " (sum of " + n + " " + image + "s)";
        t.append(String.format(Locale.ROOT, "%-44s %14s %11s %15s%n", "method", "time s" + (n == 1 ? "" : ", sum"),
            "samples/px", "PSNR dB"));
        row(t, "full depth (the references)", sum(r, f -> f.reference().seconds()),
            mean(r, f -> f.reference().samplesPerPixel()), "reference");
        row(t, "lass --learn (learning included)", r.lassSeconds(), r.lassSamples() / n,
            range(r.frames().stream().map(f -> f.lass().psnr()).toList()));
        if (r.allBracketed()) {
            row(t, "Sunflow's rule at each " + image + "'s lass PSNR", r.ruleSeconds(), r.ruleSamples() / n, "(equal)");
        }
        for (int i = 0; i < spec.contrasts().size(); i++) {
            int k = i;
            List<EqualPsnr.Point> points = r.frames().stream().map(f -> f.sweep().get(k)).toList();
            row(t, "Sunflow's rule, -contrast " + spec.contrasts().get(i) + " (replayed)", Double.NaN,
                points.stream().mapToDouble(EqualPsnr.Point::samplesPerPixel).average().orElse(Double.NaN),
                range(points.stream().map(EqualPsnr.Point::psnr).toList()));
        }
        t.append('\n');
        t.append(spec.animated() ? "--learn prices its learning for all frames: frame " + spec.frames().start()
            + " pays for any learning,\nlater frames trace no full-depth patch and train nothing.\n" : "--learn --store: the first view"
            + " learns and stores its model;\nthe others match it on patches of their own (no training).\n");
        if (r.allBracketed()) {
            t.append(String.format(Locale.ROOT, "lass at equal PSNR on the rule's front%s: %.3fx its samples, %.3fx its"
                + " time.%n", unit, r.samplesRatio(), r.timeRatio()));
            if (spec.animated() && n > 1) {
                // Where the cost is: the first frame pays for the learning, the others only use the model.
                List<DemoRun.Frame> later = r.frames().subList(1, n);
                DemoRun.Frame first = r.frames().get(0);
                t.append(String.format(Locale.ROOT, "  frame %d alone (%s): %.3fx the samples, %.3fx the time; frames"
                    + " %d-%d: %.3fx, %.3fx.%n", first.shot().frame(), first.learning().words,
                    first.lass().samplesPerPixel() / first.ruleSamples(), first.lass().seconds() / first.ruleSeconds(),
                    later.get(0).shot().frame(), later.get(later.size() - 1).shot().frame(),
                    later.stream().mapToDouble(f -> f.lass().samplesPerPixel()).sum()
                        / later.stream().mapToDouble(DemoRun.Frame::ruleSamples).sum(),
                    later.stream().mapToDouble(f -> f.lass().seconds()).sum()
                        / later.stream().mapToDouble(DemoRun.Frame::ruleSeconds).sum()));
            }
        } else {
            t.append("Some " + image + "'s PSNR lies outside the rule's sweep: no whole-run figure at equal PSNR.\n");
        }
        t.append(String.format(Locale.ROOT, "%n%-15s %-21s %8s %7s %6s   %-26s %8s %7s%n", image, "lass --learn",
            "PSNR dB", "spp", "s", "rule at that PSNR: spp, s", "samples", "time"));
        for (DemoRun.Frame f : r.frames()) {
            String rule = f.bracket() == null ? "outside the sweep" : String.format(Locale.ROOT, "%.3f, %.2f (%s)",
                f.ruleSamples(), f.ruleSeconds(), f.bracket().contrasts());
            t.append(String.format(Locale.ROOT, "%-15s %-21s %8.2f %7.3f %6.2f   %-26s %8s %7s%n", f.shot().label(),
                f.learning().words, f.lass().psnr(), f.lass().samplesPerPixel(), f.lass().seconds(), rule,
                ratio(f.lass().samplesPerPixel(), f.ruleSamples()), ratio(f.lass().seconds(), f.ruleSeconds())));
        }
        t.append(String.format(Locale.ROOT, "%nThe rule's samples and PSNR at each contrast are replays of the full-depth"
            + " samples (%s);%nits times are real renders of Sunflow's bucket sampler at the two contrasts that bracket"
            + " each %s's PSNR,%ninterpolated log-linearly in PSNR. Times are single runs on this machine, as loaded as"
            + " it is%n(load average %.1f at the start, %.1f at the end, %d cores). The demo took %.1f s (%.1f CPU"
            + " seconds).%n", r.replayMismatches().isEmpty() ? "exact: the real renders traced the same samples and PSNR"
            : "NOT equal to the real renders: " + String.join("; ", r.replayMismatches()), image, r.loadAtStart(),
            r.loadAtEnd(), Runtime.getRuntime().availableProcessors(), r.wallSeconds(), r.cpuSeconds()));
        return t.toString();
    }

    private static void row(StringBuilder t, String method, double seconds, double spp, String psnr) {
        t.append(String.format(Locale.ROOT, "%-44s %14s %11.3f %15s%n", method,
            Double.isNaN(seconds) ? "-" : String.format(Locale.ROOT, "%.2f", seconds), spp, psnr));
    }

    private static String ratio(double a, double b) {
        return Double.isNaN(b) ? "" : String.format(Locale.ROOT, "%.3fx", a / b);
    }

    private static double sum(DemoRun.Result r, java.util.function.ToDoubleFunction<DemoRun.Frame> v) {
        return r.frames().stream().mapToDouble(v).sum();
    }

    private static double mean(DemoRun.Result r, java.util.function.ToDoubleFunction<DemoRun.Frame> v) {
        return r.frames().stream().mapToDouble(v).average().orElse(Double.NaN);
    }

    /** A PSNR or the range of several, e.g. {@code 43.10-45.21}. */
    private static String range(List<Double> psnrs) {
        double lo = psnrs.stream().mapToDouble(Double::doubleValue).min().orElse(Double.NaN);
        double hi = psnrs.stream().mapToDouble(Double::doubleValue).max().orElse(Double.NaN);
        return lo == hi ? String.format(Locale.ROOT, "%.2f", lo) : String.format(Locale.ROOT, "%.2f-%.2f", lo, hi);
    }
}
