package org.lass.gui;

import java.util.Locale;
import java.util.concurrent.atomic.AtomicInteger;

import org.lass.learning.LearnPlan;
import org.lass.learning.Learner;
import org.lass.learning.WaveControl;
import org.lass.render.RenderResult;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.RenderSession;
import org.lass.sampling.SamplerSettings;

/**
 * The phases of a render that learns ({@code --learn}, a model's match, {@code --quality}) in the
 * window's status line. The render job sets the session up as {@code lass render} does; this only
 * watches it: it wraps the session's {@link LearnPlan} (before the render starts) so that each
 * full-depth patch and the step between the phases are told to the model, and keeps the policy the
 * learning handed the buckets for the inspector. Neither changes what is rendered. At the end the
 * status line gives the split and, for a quality render, the estimate, from the typed result.
 */
final class LearnPreview {
    private final PreviewModel model;
    /** The patches the learning will trace: the plan's, or more once the match's aim asks for them. */
    private volatile int patches;
    private final AtomicInteger patchesSeen = new AtomicInteger();
    private volatile PolicyFactory learnedFactory;
    private volatile boolean waves;

    private LearnPreview(PreviewModel model, int patches) {
        this.model = model;
        this.patches = patches;
    }

    /**
     * Watches {@code session}'s learning, or returns null when it renders in one phase. Call before the
     * render starts.
     */
    static LearnPreview watch(RenderSession session, PreviewModel model) {
        LearnPlan plan = session != null && session.learnPlan() instanceof LearnPlan p ? p : null;
        if (plan == null) {
            return null;
        }
        LearnPreview watcher = new LearnPreview(model, plan.patches());
        Learner learner = plan.learner();
        session.learnFirst(new LearnPlan(plan.patches(), plan.rule(), plan.trains(), plan.frames(), plan.budgeted(),
            (sequence, geometry, grid) -> {
                plan.observer().bucketDone(sequence, geometry, grid);
                watcher.patchDone();
            }, new Learner.Forwarding() {
                @Override
                public Learner delegate() {
                    return learner;
                }

                @Override
                public PolicyFactory learn(SamplerSettings settings) throws Exception {
                    model.setPhase(plan.trains() ? "training on the full-depth patches' nodes, then the cutoff"
                        : "matching the model's cutoff on the full-depth patches");
                    PolicyFactory factory = learner.learn(settings);
                    watcher.learnedFactory = factory;
                    return factory;
                }

                @Override
                public boolean cannotWin(SamplerSettings settings) throws Exception {
                    model.setPhase("checking a model of the first patches against Sunflow's rule");
                    return learner.cannotWin(settings);
                }

                @Override
                public int aimPatches(SamplerSettings settings, org.lass.learning.LearnBudget.Estimate budget) {
                    int asked = learner.aimPatches(settings, budget);
                    watcher.patches = Math.max(watcher.patches, Math.min(asked, plan.aimedCap()));
                    return asked;
                }

                @Override
                public WaveControl waves() {
                    WaveControl control = learner.waves();
                    watcher.waves = control != null;
                    model.setPhase(control != null ? "phase 2: the buckets in waves, each set to the quality target"
                        : "phase 2: the buckets with the learned model");
                    return control;
                }
            }, plan.aimedCap()));
        model.setPhase("phase 1: full-depth patches 0/" + plan.patches());
        return watcher;
    }

    private void patchDone() {
        model.setPhase("phase 1: full-depth patches " + patchesSeen.incrementAndGet() + "/" + patches);
    }

    /** The policy the learning gave the buckets, or null (before it, or when the probe sent them to the rule). */
    PolicyFactory learnedFactory() {
        return learnedFactory;
    }

    /** Whether the buckets rendered in waves, each with its own setting (a render to a quality). */
    boolean renderedInWaves() {
        return waves;
    }

    /** One line for the status: the phases' buckets, times and samples per pixel, and the quality reached. */
    static String summary(RenderResult.Learning learning) {
        StringBuilder text = new StringBuilder();
        RenderResult.Patches full = learning.patches();
        if (full != null) {
            text.append(String.format(Locale.ROOT, "full-depth %d patches %.2f s %.3f spp", full.count(), full.seconds(),
                full.samplesPerPixel()));
        }
        RenderResult.Training training = learning.training();
        if (training != null) {
            text.append(String.format(Locale.ROOT, ", training %.2f s (%s)", training.seconds(),
                training.constantNote() != null ? training.constantNote() : "REPTree, " + training.instances() + " nodes"));
        }
        RenderResult.Match match = learning.match();
        if (match != null) {
            text.append(String.format(Locale.ROOT, ", cutoff %s matched to contrast's error (%s)", match.cutoff(),
                match.reached() ? "reached" : "not reached"));
        }
        if (learning.outcome() == RenderResult.Outcome.RULE_BY_PROBE) {
            text.append(", learning would not pay for itself: Sunflow's rule renders");
        } else if (learning.outcome() == RenderResult.Outcome.RULE_BY_MATCH) {
            text.append(", the model was not cheaper than Sunflow's rule: the rule renders");
        }
        RenderResult.Buckets buckets = learning.buckets();
        if (buckets != null) {
            text.append(String.format(Locale.ROOT, ", buckets %d %.2f s %.3f spp", buckets.count(), buckets.seconds(),
                buckets.samplesPerPixel()));
        }
        if (learning.quality() != null) {
            text.append("; ").append(quality(learning.quality()));
        }
        return text.toString();
    }

    /** A quality render's estimate: "quality 40 dB: estimated 40.12 dB (39.70..40.55 at 90%), met". */
    static String quality(RenderResult.Quality q) {
        return String.format(Locale.ROOT, "quality %s dB: estimated %.2f dB (%.2f..%.2f at %.0f%%), %s%s",
            trimmed(q.target()), q.estimate(), q.lower(), q.upper(), 100 * q.confidence(), q.met() ? "met" : "not met",
            q.cheapest() ? " (every wave took the cheapest setting)" : "");
    }

    private static String trimmed(double value) {
        return value == Math.rint(value) ? String.valueOf((long) value) : String.valueOf(value);
    }
}
