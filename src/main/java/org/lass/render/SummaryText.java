package org.lass.render;

import java.util.Locale;

import org.lass.learning.LearnBudget;
import org.lass.metrics.ErrorReport;
import org.lass.scene.RenderSummary;
import org.lass.training.RenderDefaults;

/**
 * The summary {@code lass render} prints, formatted from a {@link RenderResult}: the one place its
 * labels and number formats are written. The text is for people; programs read the result (or
 * {@code --json}).
 */
public final class SummaryText {
    private SummaryText() {
    }

    /**
     * The summary lines of {@code result}, in the order {@code lass render} prints them (with a
     * Spark part, as {@code lass spark} prints them).
     */
    public static RenderSummary of(RenderResult result) {
        if (result.spark() != null) {
            return spark(result, result.spark());
        }
        RenderSummary summary = new RenderSummary();
        RenderResult.Frame frame = result.frame();
        if (frame != null) {
            summary.add("frame", frame.frame() + " of " + frame.first() + ".." + frame.last());
        }
        RenderResult.Samples samples = result.samples();
        summary.add("scene", result.scene())
            .add("resolution", result.width() + "x" + result.height())
            .add("sampler", result.sampler())
            .add("aa min/max", result.aaMin() + " " + result.aaMax())
            .add("filter", result.filter())
            .add("primary samples/pixel", String.format(Locale.ROOT, "%.3f", samples.primarySamplesPerPixel()))
            .add("eye rays", Long.toString(samples.eyeRays()))
            .add("total rays", Long.toString(samples.totalRays()))
            .add("wall time", String.format(Locale.ROOT, "%.3f s", result.wallTimeSeconds()));
        if (result.lass() != null) {
            session(result.lass(), summary);
        }
        if (result.reference() != null) {
            ErrorReport report = result.reference().error();
            summary.add("reference", result.reference().image());
            summary.add("RMSE", String.format(Locale.ROOT, "%.6f", report.rmse()));
            summary.add("PSNR", report.psnrText() + " dB");
            summary.add("largest pixel error", String.format(Locale.ROOT, "%.4f (summed RGB)", report.maxPixelError()));
            summary.add("visible errors", String.format(Locale.ROOT, "%d pixels (summed RGB error > 0.1)",
                report.visibleErrorPixels()));
        }
        RenderResult.Files files = result.files();
        if (files.heatmap() != null) {
            summary.add("heatmap", files.heatmap());
        }
        RenderResult.DumpedInstances dump = result.lass() == null ? null : result.lass().trainingDump();
        if (dump != null) {
            summary.add("training instances", String.format(Locale.ROOT, "%d (%d refine, %d non-finite corners mapped)",
                dump.instances(), dump.refine(), dump.nonFiniteCorners()));
        }
        if (files.model() != null) {
            summary.add("model", files.model() + (files.trainingReport() == null ? ""
                : " (report " + files.trainingReport() + ")"));
        }
        if (files.arff() != null) {
            summary.add("arff", files.arff());
        }
        if (files.image() != null) {
            summary.add("output", files.image());
        }
        return summary;
    }

    private static void session(RenderResult.Session s, RenderSummary summary) {
        RenderResult.Learning learning = s.learning();
        RenderResult.Outcome outcome = learning == null ? RenderResult.Outcome.LEARNED : learning.outcome();
        RenderResult.OracleRule oracle = s.oracleRule();
        summary.add("policy", s.policy() + (outcome == RenderResult.Outcome.RULE_BY_PROBE ? " (Sunflow's contrast rule:"
            + " learning would not pay for itself)" : outcome == RenderResult.Outcome.RULE_BY_MATCH
            ? " (Sunflow's contrast rule: " + s.model() + " was not cheaper at its quality)" : s.model() != null ? " ("
            + s.model() + ", cutoff " + trimmed(s.cutoff()) + ")" : oracle != null ? " (" + oracle.label() + " label, T "
            + oracle.threshold() + ", level scale " + oracle.levelScale() + ")" : ""));
        summary.add("grid samples/pixel", String.format(Locale.ROOT, "%.3f", s.gridSamplesPerPixel()));
        if (s.stored() != null) {
            stored(s.stored(), summary);
        }
        if (learning != null) {
            learning(learning, s.cutoff(), summary);
            if (s.stored() == null && learning.check() != null) {
                cutoffCheck("saved cutoff", learning.check(), "a match of a model saved without a cutoff", summary);
            }
        }
        StringBuilder levels = new StringBuilder();
        for (RenderResult.Level level : s.levels()) {
            if (levels.length() > 0) {
                levels.append(", ");
            }
            levels.append(String.format(Locale.ROOT, "level %d: %d/%d", level.level(), level.refined(), level.visited()));
        }
        summary.add("nodes refined/visited", s.levels().isEmpty() ? "none (aa " + s.minDepth() + " " + s.maxDepth() + ")"
            : levels.toString());
        summary.add("time deciding", String.format(Locale.ROOT, "%.2f%% of render thread time", 100 * s.policyShare()));
        if (s.oracleLookAheadSamples() > 0) {
            summary.add("oracle look-ahead", s.oracleLookAheadSamples() + " samples traced to compute labels (not counted"
                + " as cost)" + (s.inexactOracle() ? "; inexact: the scene's irradiance cache depends on the tracing order"
                : ""));
        }
        if (s.nonFiniteSamples() > 0) {
            summary.add("non-finite samples", Long.toString(s.nonFiniteSamples()));
        }
    }

    /** The model store's part: the entry used (and what its learning cost then), or the entry written. */
    private static void stored(RenderResult.Stored st, RenderSummary summary) {
        String cost = st.patches() < 0 ? "" : String.format(Locale.ROOT, "; its learning: %d patches, %.2f s, %d samples",
            st.patches(), st.seconds(), st.samples());
        String ignored = st.ignored() == null ? "" : " (an unusable entry there was ignored: " + st.ignored() + ")";
        if (st.hit()) {
            summary.add("model store", "used " + st.entry() + ", learned on " + st.learnedOn()
                + (st.learnedAt() == null ? "" : " at " + st.learnedAt()) + cost + "; nothing trained in this render");
            if (st.check() != null) {
                cutoffCheck("stored cutoff", st.check(), "a match without a store", summary);
            }
        } else if (st.written()) {
            summary.add("model store", "stored " + st.entry() + cost + ignored);
        } else {
            summary.add("model store", "nothing stored at " + st.entry() + " (no model was learned)" + ignored);
        }
    }

    /** A given cutoff's check on the probe's patches: what it measured and whether the cutoff was kept. */
    private static void cutoffCheck(String name, RenderResult.CutoffCheck c, String otherwise, RenderSummary summary) {
        summary.add(name, String.format(Locale.ROOT, "%s on %d probe patches: error %.4g against the"
                + " rule's %.4g (at least %.3fx, %.0f%% sure), %.3fx its samples: %s", trimmed(c.cutoff()),
            c.patches(), c.error(), c.ruleError(), c.lowerRatio(), 100 * RenderDefaults.MATCH_CONFIDENCE,
            c.sampleRatio(), c.kept() ? "kept, no other patch traced"
                : "refused, it misjudges this image (the render goes on as " + otherwise + " does)"));
    }

    /** The split of a learning render: the probe, full-depth patches, training, the match, the buckets. */
    private static void learning(RenderResult.Learning l, double cutoff, RenderSummary summary) {
        RenderResult.Budget budget = l.budget();
        if (budget != null) {
            summary.add("learning budget", String.format(Locale.ROOT, "on %d probe patches the rule takes %.3f and the"
                    + " oracle %.3f of full depth's samples: at most %.3f samples/pixel to save, %.0f samples a patch"
                    + " beyond the rule, %d for training and the match: %s", budget.probed(), budget.ruleShare(),
                budget.oracleShare(), budget.possibleSavingPerPixel(), budget.costPerPatch(), budget.fixedCost(),
                budget.given() ? budget.patches() + " patches (" + (l.quality() != null ? "--quality" : "--learn-share")
                    + ")" : budget.fallsBack()
                    ? "learning would cost more than " + trimmed(LearnBudget.SHARE_OF_SAVING) + " of that, so the buckets render with"
                    + " the rule" : budget.grown() ? budget.bought() + " patches, grown to " + budget.patches()
                    + " for the match's aim" : budget.patches() + " patches"));
        }
        RenderResult.Patches patches = l.patches();
        if (patches != null) {
            summary.add("full-depth patches", String.format(Locale.ROOT, "%d of %dx%d pixels (%.2f%% of the image), %.2f s,"
                    + " %.3f samples/pixel", patches.count(), patches.side(), patches.side(), 100.0 * patches.imageShare(),
                patches.seconds(), patches.samplesPerPixel()));
        }
        RenderResult.Training training = l.training();
        if (training != null) {
            summary.add("training", String.format(Locale.ROOT, "%.2f s (%.2f s building, %.2f s compiling), %s on %d of"
                    + " %d instances (%d refine), no cross-validation", training.seconds(), training.buildSeconds(),
                training.compileSeconds(), training.classifier(), training.instancesUsed(), training.instances(),
                training.refine()));
        }
        RenderResult.Match match = l.match();
        if (match != null) {
            summary.add("quality match", String.format(Locale.ROOT, "cutoff %s (spread %s) in %.2f s (%d tried): on %d"
                    + " %s patches error %.4g against contrast %s's %.4g (%s %.3fx allowed, %.0f%% sure) with"
                    + " %.3fx its samples", trimmed(match.cutoff()), trimmed(match.spread()), match.seconds(),
                match.tried(), l.matchPatches(), match.heldOut() ? "held-out full-depth" : "training", match.error(),
                trimmed(l.contrast()), match.ruleError(), match.reached() ? "within" : "not within", match.slack(),
                100 * match.confidence(), match.sampleRatio()));
            if (l.outcome() != RenderResult.Outcome.LEARNED) {
                boolean early = match.early() && l.patches() != null;
                String model = early ? "a model of the first " + l.patches().count() + " full-depth patches"
                    : "on the full-depth patches the model";
                String loses = match.reached() ? "needs more samples than" : "reaches at no cutoff the error of";
                summary.add("note", model + " " + loses + " Sunflow's contrast " + trimmed(l.contrast())
                    + ": the buckets render with the rule" + (early ? ", and the other patches are not traced" : "")
                    + " (a saved model keeps cutoff " + trimmed(match.cutoff()) + ")");
            }
        }
        if (l.uninformative()) {
            summary.add("note", "Sunflow's contrast rule makes no error on the " + l.matchPatches()
                + " held-out full-depth patches, so they cannot set the cutoff: the model keeps cutoff "
                + trimmed(cutoff));
        }
        if (training != null && training.constantNote() != null) {
            summary.add("note", training.constantNote() + " (the training patches hold a single class)");
        }
        if (l.quality() != null) {
            quality(l.quality(), summary);
        }
        if (l.reuse() != null) {
            reuse(l.reuse(), summary);
        }
        RenderResult.Cost cost = l.cost();
        if (cost != null) {
            summary.add("learning cost", String.format(Locale.ROOT, "%.3f samples/pixel beyond the rule's in the patches"
                    + " (estimated from the probe), %.2f s patches, %.2f s training and match", cost.samplesPerPixel(),
                cost.patchSeconds(), cost.learnSeconds()));
        }
        RenderResult.Buckets buckets = l.buckets();
        if (buckets != null) {
            summary.add("buckets", String.format(Locale.ROOT, "%d, %.2f s, %.3f samples/pixel", buckets.count(),
                buckets.seconds(), buckets.samplesPerPixel()));
        }
    }

    /** A later frame of {@code -anim} that rendered with an earlier frame's learning. */
    private static void reuse(RenderResult.Reuse r, RenderSummary summary) {
        String how = r.rematched() ? String.format(Locale.ROOT, "frame %d's model, its cutoff matched on this frame's"
            + " own full-depth patches (%.3f samples/pixel): the frame before was misjudged", r.fromFrame(),
            r.patchSamplesPerPixel()) : Double.isNaN(r.startRatio()) ? "frame " + r.fromFrame() + "'s model and cutoff,"
            + " no full-depth patches" : String.format(Locale.ROOT, "frame %d's model and held-out patches, no"
            + " full-depth patches: measured/predicted error %.3g at the first wave, %.3g over the frame%s", r.fromFrame(),
            r.startRatio(), r.endRatio(), r.misjudged() ? "; misjudged (the target outside the estimate's interval by"
            + " more than its width), so the next frame matches on patches of its own" : "");
        summary.add("reused", how);
    }

    /** A render to a PSNR: its target and waves, and what its probes estimate of the image (local or on Spark). */
    private static void quality(RenderResult.Quality q, RenderSummary summary) {
        summary.add("quality target", String.format(Locale.ROOT, "%s dB: %s%s", trimmed(q.target()), q.policy(),
            q.waves().isEmpty() ? "" : " (" + q.waves() + ")"));
        summary.add("estimated PSNR", String.format(Locale.ROOT, "%s (%s to %s at %.0f%% confidence): %d pixels drawn"
                + " over the image, %d samples traced to measure them", db(q.estimate()), db(q.lower()), db(q.upper()),
            100 * q.confidence(), q.drawn(), q.traced()));
        summary.add("quality met", q.met() ? String.format(Locale.ROOT, "yes, with %.0f%% confidence", 100 * q.confidence())
            : q.estimate() >= q.target() ? String.format(Locale.ROOT, "by the estimate, but not with %.0f%% confidence",
            100 * q.confidence()) : "no: the estimate is under the target");
        if (q.cheapest()) {
            summary.add("quality note", "every wave took the cheapest setting of its family, so the image lies"
                + " above the target at the least this render traces: a lower target would cost no less");
        }
    }

    /**
     * {@code lass spark}'s summary: the image and its rays, where and how the frame was rendered,
     * the time of each stage, and the task attempts Spark retried.
     */
    private static RenderSummary spark(RenderResult result, SparkResult spark) {
        RenderSummary summary = new RenderSummary();
        RenderResult.Frame frame = result.frame();
        if (frame != null) {
            summary.add("frame", frame.frame() + " of " + frame.first() + ".." + frame.last());
        }
        RenderResult.Samples samples = result.samples();
        SparkResult.Tasks tasks = spark.tasks();
        SparkResult.Shipped shipped = spark.shipped();
        SparkResult.Stages stages = spark.stages();
        summary.add("scene", result.scene())
            .add("resolution", result.width() + "x" + result.height())
            .add("sampler", result.sampler() + " (" + spark.policy() + ")")
            .add("aa min/max", result.aaMin() + " " + result.aaMax())
            .add("filter", result.filter())
            .add("primary samples/pixel", String.format(Locale.ROOT, "%.3f", samples.primarySamplesPerPixel()))
            .add("eye rays", Long.toString(samples.eyeRays()))
            .add("total rays", Long.toString(samples.totalRays()))
            .add("master", spark.master())
            .add("executors used", spark.executors().size() + " (" + String.join(", ", spark.executors().stream()
                .map(SparkResult.Executor::name).toList()) + ")")
            .add("tasks", String.format(Locale.ROOT, "%d of %d buckets (%dx%d of %d px)", tasks.count(), tasks.buckets(),
                tasks.bucketsX(), tasks.bucketsY(), tasks.bucketSize()))
            .add("shipped", shipped == null ? "none (--shared-fs)" : String.format(Locale.ROOT,
                "scene folder %d files, %.1f kB%s", shipped.sceneFiles(), shipped.sceneBytes() / 1e3,
                shipped.modelBytes() == null ? "" : String.format(Locale.ROOT, "; model %.1f kB", shipped.modelBytes() / 1e3)));
        if (spark.stored() != null) {
            stored(spark.stored(), summary); // the local render's lines: the store lives on the driver
        }
        summary.add("stage: checks on the driver", seconds(stages.checks()))
            .add("stage: spark start-up", seconds(stages.sparkStartup()) + (stages.executors() > 0 ? ", executors "
                + seconds(stages.executors()) : ""))
            .add("stage: render", seconds(stages.render()) + String.format(Locale.ROOT,
                " (in tasks: %.3f s loading scenes, %.3f s rendering)", stages.taskLoading(), stages.taskRendering()));
        SparkResult.DriverLearning learning = spark.learning();
        if (learning != null) {
            String description = learning.outcome() == RenderResult.Outcome.RULE_BY_PROBE ? "Sunflow's contrast rule (learning would not pay for itself)" : learning.classifier()
                + (learning.outcome() == RenderResult.Outcome.LEARNED ? ""
                : ", not cheaper than Sunflow's rule at its quality: the rule renders");
            summary.add("  learning on the driver", String.format(Locale.ROOT, "%.3f s: %d full-depth patches, %s%s",
                learning.seconds(), learning.patches(), description, learning.outcome() == RenderResult.Outcome.LEARNED
                    ? ", cutoff " + learning.cutoff() : ""));
            summary.add("  buckets", String.format(Locale.ROOT, "%d, %d tasks, %.3f s (each task traces the driver's"
                + " patches in its buckets again)", learning.buckets(), learning.tasks(), learning.bucketSeconds()));
            for (SparkResult.Wave wave : learning.waves()) {
                summary.add("    wave " + wave.wave(), String.format(Locale.ROOT, "%d buckets, %d tasks, %.3f s: %s",
                    wave.buckets(), wave.tasks(), wave.seconds(), wave.policy()));
            }
        }
        summary.add("stage: assemble and write", seconds(stages.assemble()))
            .add("wall time", seconds(result.wallTimeSeconds()));
        if (learning != null && learning.quality() != null) {
            quality(learning.quality(), summary);
        }
        if (result.files().image() != null) {
            summary.add("output", result.files().image());
        }
        if (spark.failedAttempts() > 0) {
            summary.add("failed task attempts", spark.failedAttempts() + ", retried by Spark (first: "
                + spark.firstFailedAttempt().text() + ")");
        }
        return summary;
    }

    private static String seconds(double seconds) {
        return String.format(Locale.ROOT, "%.3f s", seconds);
    }

    private static String db(double v) {
        return Double.isInfinite(v) ? "inf dB" : String.format(Locale.ROOT, "%.2f dB", v);
    }

    /** A number with at most four decimals and no trailing zeros ({@code 0.05}, {@code 2}). */
    static String trimmed(double v) {
        String text = String.format(Locale.ROOT, "%.4f", v);
        return text.replaceAll("0+$", "").replaceAll("\\.$", "");
    }
}
