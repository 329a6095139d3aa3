package org.lass.render;

import java.util.List;
import java.util.Objects;

import org.lass.metrics.ErrorReport;

/**
 * What one render produced, typed: the figures {@code lass render} prints as its summary
 * ({@link SummaryText}) and as {@code --json} ({@link ResultJson}), for callers that read them
 * in-process instead of parsing text. Immutable; only what the render measured, nothing derived
 * beyond what the summary prints. Sections that do not apply are null (no lass sampler, no
 * learning, no reference, not on Spark). {@code lass spark} gives one per frame too, with its
 * {@link SparkResult} part.
 *
 * @param frame the frame of an animation ({@code -anim}), or null
 * @param scene the scene file as given
 * @param width image width in pixels
 * @param height image height in pixels
 * @param sampler Sunflow's sampler name ({@code lass} for lass's policies)
 * @param aaMin the scene's {@code aa.min}
 * @param aaMax the scene's {@code aa.max}
 * @param filter the pixel filter's name
 * @param samples primary samples and rays
 * @param wallTimeNanos wall-clock time of the render call
 * @param lass lass's sampler session (policy, grid samples, learning), or null for Sunflow's own sampler
 *     and for a render on Spark (whose tasks keep their sessions; the policy is in {@code spark})
 * @param reference the error against {@code --reference}, or null without one
 * @param files what the render wrote
 * @param spark how {@code lass spark} rendered the frame, or null for a local render
 */
public record RenderResult(Frame frame, String scene, int width, int height, String sampler, int aaMin, int aaMax,
                           String filter, Samples samples, long wallTimeNanos, Session lass, Reference reference,
                           Files files, SparkResult spark) {
    public RenderResult {
        Objects.requireNonNull(scene, "scene");
        Objects.requireNonNull(samples, "samples");
        Objects.requireNonNull(files, "files");
    }

    /** A local render's result (no Spark part). */
    public RenderResult(Frame frame, String scene, int width, int height, String sampler, int aaMin, int aaMax,
                        String filter, Samples samples, long wallTimeNanos, Session lass, Reference reference,
                        Files files) {
        this(frame, scene, width, height, sampler, aaMin, aaMax, filter, samples, wallTimeNanos, lass, reference, files,
            null);
    }

    /** Wall time in seconds. */
    public double wallTimeSeconds() {
        return wallTimeNanos / 1e9;
    }

    /** The same result as a frame of an animation. */
    public RenderResult withFrame(Frame f) {
        return new RenderResult(f, scene, width, height, sampler, aaMin, aaMax, filter, samples, wallTimeNanos, lass,
            reference, files, spark);
    }

    /** The same result with the image file written ({@code -o}). */
    public RenderResult withImage(String image) {
        return new RenderResult(frame, scene, width, height, sampler, aaMin, aaMax, filter, samples, wallTimeNanos, lass,
            reference, files.withImage(image), spark);
    }

    /** A frame of {@code -anim FIRST LAST}. */
    public record Frame(int frame, int first, int last) {
    }

    /**
     * Sunflow's ray counters of the render.
     *
     * @param primarySamplesPerPixel eye rays per image pixel
     */
    public record Samples(double primarySamplesPerPixel, long eyeRays, long shadowRays, long reflectionRays,
                          long glossyRays, long refractionRays, long totalRays) {
    }

    /**
     * lass's sampler session.
     *
     * @param policy the session's policy name (e.g. {@code contrast}, {@code learned in the render})
     * @param model the query back end's description when a model decides, else null
     * @param cutoff the model's cutoff (meaningful with a model)
     * @param oracleRule the oracle's label settings when the policy is {@code oracle}, else null
     * @param gridSamplesPerPixel samples the sampler's grid traced per pixel
     * @param learning the phases of a learning ({@code --learn}) or matching ({@code --match}) render, or null
     * @param levels nodes refined and visited per level, coarsest first (empty when the grid has one depth)
     * @param minDepth the grid's coarsest depth
     * @param maxDepth the grid's finest depth
     * @param policyShare the share of render thread time spent deciding, in [0, 1]
     * @param oracleLookAheadSamples samples the oracle traced to compute its labels (not cost), 0 otherwise
     * @param inexactOracle whether the oracle's image is inexact (an order-dependent shading cache)
     * @param nonFiniteSamples samples with a non-finite channel
     * @param trainingDump the instances a {@code --train} render wrote, or null
     * @param stored the model store's entry this render used or wrote ({@code --store}), or null
     */
    public record Session(String policy, String model, double cutoff, OracleRule oracleRule, double gridSamplesPerPixel,
                          Learning learning, List<Level> levels, int minDepth, int maxDepth, double policyShare,
                          long oracleLookAheadSamples, boolean inexactOracle, long nonFiniteSamples,
                          DumpedInstances trainingDump, Stored stored) {
        public Session {
            Objects.requireNonNull(policy, "policy");
            levels = List.copyOf(levels);
        }
    }

    /**
     * A render with a model store ({@code --store DIR}): the entry its key names, and whether the
     * render used it (a hit: no training; the stored cutoff checked on the probe's full-depth
     * patches, and matched on more of them only when they show it misjudges this image) or learned
     * and wrote it.
     *
     * @param key the entry's key (hex SHA-256 of the scene's set and the learning's settings)
     * @param entry the entry's model file
     * @param hit whether the stored model rendered this image
     * @param written whether this render wrote the entry (false on a hit, or when it learned no model)
     * @param learnedOn the scene the stored model was learned on (this render's scene when written)
     * @param learnedAt when it was learned (ISO-8601), or null when unknown
     * @param patches full-depth patches its learning traced, -1 when unknown
     * @param seconds what its learning took (patches, training and match), -1 when unknown
     * @param samples samples its patches traced, -1 when unknown
     * @param ignored why an entry found at the key was ignored (then learned and replaced), or null
     * @param outcome what the stored model's learning rendered with ({@link Outcome#name}), or null when
     *     unknown (a sidecar without it)
     * @param check a hit's check of the stored cutoff on its probe's patches, or null (no check: not a
     *     hit, a cutoff or a share or a quality given, an entry whose learning did not render with its
     *     model, or a probe that sent the render to the rule)
     */
    public record Stored(String key, String entry, boolean hit, boolean written, String learnedOn, String learnedAt,
                         int patches, double seconds, long samples, String ignored, String outcome,
                         CutoffCheck check) {
        public Stored {
            Objects.requireNonNull(key, "key");
            Objects.requireNonNull(entry, "entry");
        }
    }

    /**
     * A check of a given cutoff (a store hit's, or the one a model given to {@code --match} was saved
     * with) on the probe's full-depth patches
     * ({@code learning.StoredCutoff}): kept unless they show, with the match's confidence, its error
     * beyond {@code --learn}'s promise over the rule's, or plainly more samples than the rule's.
     *
     * @param cutoff the cutoff checked
     * @param patches the probe's patches it was checked on
     * @param error the model's squared error on them at the cutoff
     * @param ruleError the rule's there
     * @param lowerRatio the lower bound of the model's error over the rule's, at the match's confidence
     * @param sampleRatio the model's samples over the rule's there
     * @param kept whether that cutoff rendered the buckets (else more patches were traced and the
     *     cutoff matched on them: the session's learning figures say so)
     */
    public record CutoffCheck(double cutoff, int patches, double error, double ruleError, double lowerRatio,
                              double sampleRatio, boolean kept) {
    }

    /** The oracle's label: kind, threshold T and level scale. */
    public record OracleRule(String label, double threshold, double levelScale) {
    }

    /** Nodes of one level (0 = one pixel) the policy refined, of those it visited. */
    public record Level(int level, long refined, long visited) {
    }

    /**
     * How many ARFF instances a {@code --train} render wrote (the counts only; the writer and the
     * training after the render are {@code render.TrainingDump}'s).
     */
    public record DumpedInstances(long instances, long refine, long nonFiniteCorners) {
    }

    /** How a learning render's buckets were rendered. */
    public enum Outcome {
        /** With the learned (or matched) model. */
        LEARNED,
        /** With Sunflow's rule: the probe found that learning would not pay for itself. */
        RULE_BY_PROBE,
        /** With Sunflow's rule: the model was not cheaper at the rule's quality on the match patches. */
        RULE_BY_MATCH
    }

    /**
     * The phases of a learning render, each null when it did not run.
     *
     * @param outcome what the buckets rendered with
     * @param contrast Sunflow's contrast threshold the learning is priced against
     * @param budget the probe's figures
     * @param patches the full-depth patches
     * @param training the training between the phases ({@code --learn} only)
     * @param match the quality match
     * @param uninformative whether the rule made no error on the held-out patches (they could not set the cutoff)
     * @param matchPatches patches the match was measured on
     * @param cost what the learning cost beyond the rule
     * @param buckets the buckets rendered after learning
     * @param quality a render to a PSNR's target and estimate, or null
     * @param reuse a later frame of {@code -anim} that rendered with an earlier frame's learning, or null
     * @param check the probe's check of the cutoff a model came with ({@code --adaptive MODEL --match}: the
     *     one it was saved with; a store hit: the stored one), or null when none was checked
     */
    public record Learning(Outcome outcome, float contrast, Budget budget, Patches patches, Training training,
                           Match match, boolean uninformative, int matchPatches, Cost cost, Buckets buckets,
                           Quality quality, Reuse reuse, CutoffCheck check) {
        public Learning {
            Objects.requireNonNull(outcome, "outcome");
        }

        /** Figures without a check of a given cutoff. */
        public Learning(Outcome outcome, float contrast, Budget budget, Patches patches, Training training,
                        Match match, boolean uninformative, int matchPatches, Cost cost, Buckets buckets,
                        Quality quality, Reuse reuse) {
            this(outcome, contrast, budget, patches, training, match, uninformative, matchPatches, cost, buckets,
                quality, reuse, null);
        }

        /** A frame's own learning (not a later frame's reuse). */
        public Learning(Outcome outcome, float contrast, Budget budget, Patches patches, Training training,
                        Match match, boolean uninformative, int matchPatches, Cost cost, Buckets buckets,
                        Quality quality) {
            this(outcome, contrast, budget, patches, training, match, uninformative, matchPatches, cost, buckets,
                quality, null);
        }

        /** The same figures with {@code frames}' reuse. */
        public Learning withReuse(Reuse frames) {
            return new Learning(outcome, contrast, budget, patches, training, match, uninformative, matchPatches, cost,
                buckets, quality, frames, check);
        }
    }

    /**
     * A later frame of {@code -anim} that rendered with what an earlier frame learned: no training,
     * and no full-depth patch unless the frame before it was misjudged.
     *
     * @param fromFrame the frame whose model (and, to a quality, whose held-out patches) it rendered with
     * @param rematched whether it matched the model on full-depth patches of its own, because the
     *     probes of the frame before showed the carried patches misjudge it
     * @param patchSamplesPerPixel samples its full-depth patches traced, per image pixel: 0 unless rematched
     * @param startRatio the ratio of measured to predicted error its first wave took (the frame
     *     before's; NaN without waves of its own aim)
     * @param endRatio that ratio over the whole frame, as its probes measured it (NaN: none)
     * @param misjudged whether its probes show the carried patches misjudge it (the target outside the
     *     estimate's interval by more than the interval's width): the next frame re-matches
     */
    public record Reuse(int fromFrame, boolean rematched, double patchSamplesPerPixel, double startRatio,
                        double endRatio, boolean misjudged) {
    }

    /**
     * A render to a PSNR ({@code --quality}): what rendered the buckets and what the image's probes
     * measured of its error.
     *
     * @param target the PSNR asked for, dB
     * @param policy the family the held-out patches chose: "model", "rule" or "full depth"
     * @param waves each wave's setting and the ratio of measured to predicted error it was set with
     * @param estimate the image's estimated PSNR against full depth
     * @param lower the PSNR it meets with {@code confidence}
     * @param upper the PSNR it stays under with {@code confidence}
     * @param drawn pixels the probes drew
     * @param traced samples they traced
     * @param met whether the image meets the target with {@code confidence}
     * @param cheapest whether every wave took its family's cheapest setting: the image is past the
     *     target at the least the render traces, so a lower target would cost no less
     */
    public record Quality(double target, String policy, String waves, double estimate, double lower, double upper,
                          double confidence, long drawn, long traced, boolean met, boolean cheapest) {
    }

    /**
     * The probe ({@code learning budget}): its patches replayed with the rule and the oracle.
     *
     * @param probed probe patches
     * @param ruleShare the rule's samples as a share of full depth's on the probe
     * @param oracleShare the oracle's samples as a share of full depth's on the probe
     * @param possibleSavingPerPixel samples per image pixel the labels could save at the rule's quality
     * @param costPerPatch samples a patch costs beyond the rule's
     * @param fixedCost training and the match, in samples
     * @param patches patches to trace in all (0: the buckets render with the rule)
     * @param given whether the count was given ({@code --learn-share})
     * @param bought the patches the allowance bought ({@code patches} unless the match's aim grew them)
     */
    public record Budget(int probed, double ruleShare, double oracleShare, double possibleSavingPerPixel,
                         double costPerPatch, long fixedCost, int patches, boolean given, int bought) {
        /** Whether the probe sent the buckets to the rule. */
        public boolean fallsBack() {
            return patches == 0;
        }

        /** Whether the match's aim grew the patches past the {@code bought} the allowance bought. */
        public boolean grown() {
            return patches > bought;
        }
    }

    /**
     * The full-depth patches.
     *
     * @param count patches traced
     * @param side a patch's side in pixels
     * @param imageShare their pixels' share of the image, in [0, 1]
     */
    public record Patches(int count, int side, double imageShare, double seconds, double samplesPerPixel) {
    }

    /**
     * Training between the phases.
     *
     * @param seconds training and compiling, as the render measured it
     * @param classifier the classifier and its options
     * @param instancesUsed instances the model was built on
     * @param instances instances the patches held
     * @param refine of those, refine instances
     * @param constantNote the trainer's warning when the patches held a single class, else null
     */
    public record Training(double seconds, double buildSeconds, double compileSeconds, String classifier,
                           int instancesUsed, long instances, long refine, String constantNote) {
    }

    /**
     * The quality match: the cutoff whose error on the match patches stays within the rule's.
     *
     * @param cutoff the cutoff chosen
     * @param spread the model's cutoff spread
     * @param seconds time matching
     * @param tried cutoffs evaluated
     * @param heldOut whether the patches were held out of training (else the training patches)
     * @param error the model's squared error on the patches at the cutoff
     * @param ruleError the rule's squared error there
     * @param reached whether the error is within the allowed {@code slack} times the rule's
     * @param slack the factor of the rule's error allowed
     * @param confidence the bootstrap confidence required, in [0, 1]
     * @param sampleRatio the model's samples over the rule's on the patches
     * @param early whether this was a model of the first patches, which lost plainly and stopped the
     *     learning there (the other patches were not traced, nothing trained again)
     */
    public record Match(double cutoff, double spread, double seconds, int tried, boolean heldOut, double error,
                        double ruleError, boolean reached, double slack, double confidence, double sampleRatio,
                        boolean early) {
    }

    /**
     * What learning cost beyond the rule.
     *
     * @param samplesPerPixel samples per image pixel beyond the rule's in the patches (estimated from the probe)
     * @param patchSeconds time tracing the patches
     * @param learnSeconds time training and matching
     */
    public record Cost(double samplesPerPixel, double patchSeconds, double learnSeconds) {
    }

    /** The buckets rendered after learning. */
    public record Buckets(int count, double seconds, double samplesPerPixel) {
    }

    /** The reference image given and the render's error against it. */
    public record Reference(String image, ErrorReport error) {
        public Reference {
            Objects.requireNonNull(image, "image");
            Objects.requireNonNull(error, "error");
        }
    }

    /**
     * Files the render wrote, each null when not written.
     *
     * @param image the image ({@code -o})
     * @param heatmap the samples-per-pixel heatmap ({@code --heatmap})
     * @param model the model ({@code --save-model} or {@code --train})
     * @param trainingReport {@code --train}'s JSON report
     * @param arff {@code --train}'s ARFF, when kept ({@code --arff})
     */
    public record Files(String image, String heatmap, String model, String trainingReport, String arff) {
        /** Nothing written. */
        public static final Files NONE = new Files(null, null, null, null, null);

        public Files withImage(String file) {
            return new Files(file, heatmap, model, trainingReport, arff);
        }
    }
}
