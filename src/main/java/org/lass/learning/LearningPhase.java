package org.lass.learning;

import java.util.ArrayList;
import java.util.List;
import org.lass.grid.SampleGrid;
import org.lass.sampling.BucketGeometry;
import org.lass.sampling.BucketPhases;
import org.lass.sampling.Patch;
import org.lass.sampling.PatchSamples;
import org.lass.sampling.Policies;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.RenderSession;
import org.lass.sampling.SamplerSettings;
import org.sunflow.system.UI;
import org.sunflow.system.UI.Module;

/**
 * The phases of a {@link LearnPlan}: the probe's patches at full depth on the render threads
 * (sequence = position in {@link LearnPatches#spreadOrder}), the budget's decision, the rest of
 * the patches it buys (more when, after a share of them, the match's aim asks: {@link
 * Learner#aimPatches}; none when the probe's patches settle it: a stored model's cutoff they
 * confirm, {@link Learner#settledByProbe}), the learner on this thread (unless the budget sends
 * the render to the rule), then every bucket in bucket order, taking the patches' samples instead
 * of tracing them again; or, for a render to a quality, the buckets in the {@link WavePhase}'s waves.
 */
final class LearningPhase {
    /**
     * Share of a learning's patches traced before {@link Learner#cannotWin} is asked: enough held-out
     * patches to see a model that cannot reach the rule, few enough that stopping there saves most
     * of the learning's cost.
     */
    static final double EARLY_SHARE = 1.0 / 3;

    private LearningPhase() {
    }

    /** Renders the plan's phases; returns the first failure, or null. */
    static Throwable render(LearnPlan plan, BucketPhases phases) {
        SamplerSettings s = phases.settings();
        RenderSession session = phases.session();
        // The planned patches in spread order, then those the match's aim may grow them to.
        List<Patch> patches = LearnPatches.spreadOrder(LearnPatches.choose(s, plan.patches()));
        int planned = patches.size();
        if (plan.aimedCap() > plan.patches()) {
            patches = LearnPatches.grownOrder(s, patches, plan.aimedCap());
        }
        PatchSamples traced = new PatchSamples();
        // The probe in two steps: its first patches alone stop a learning that plainly cannot pay.
        int early = Math.min(LearnBudget.EARLY_PROBE, planned);
        int probe = Math.min(LearnBudget.PROBE, planned);
        List<SampleGrid> probeGrids = new ArrayList<>();
        BucketPhases.PhaseResult full = phases.tracePatches(patches, 0, early, plan.observer(), traced, probeGrids);
        LearnBudget.Estimate budget = null;
        long checkNanos = 0;
        if (full.failure() == null && !phases.stopped()) {
            budget = LearnBudget.decide(geometries(patches, early), probeGrids, plan.rule(), plan.trains(),
                plan.frames(), s, planned);
            // A learner that may settle on the probe (a stored cutoff to check) trains nothing, and no later
            // decision follows a settled probe: the rest of the probe, all it would pay, must be within the
            // allowance the first patches show.
            boolean settles = plan.learner().settlesOnProbe();
            boolean unpaid = settles ? !budget.pays((probe - early) * budget.costPerPatch()) : budget.plainlyUnpaid();
            if (!plan.budgeted() || !unpaid) {
                BucketPhases.PhaseResult more = phases.tracePatches(patches, early, probe, plan.observer(), traced,
                    probeGrids);
                full = new BucketPhases.PhaseResult(full.stats().plus(more.stats()), more.failure());
                if (more.failure() == null) {
                    budget = LearnBudget.decide(geometries(patches, probe), probeGrids, plan.rule(), plan.trains(),
                        plan.frames(), s, planned);
                }
            }
            if (!plan.budgeted()) {
                budget = budget.given(planned);
            }
            // A stored model whose cutoff the probe's patches confirm needs no further patch, and renders
            // even where the budget would not buy a learning: it is paid for, the probe was its whole price.
            boolean settled = false;
            if (full.failure() == null && settles && full.stats().buckets() >= probe && !phases.stopped()) {
                long c0 = System.nanoTime();
                try {
                    settled = plan.learner().settledByProbe(s);
                } catch (Exception | LinkageError e) {
                    session.learned(full.stats(), 0, null);
                    return e;
                }
                checkNanos += System.nanoTime() - c0;
                if (settled) {
                    budget = budget.settledAt(full.stats().buckets());
                }
            }
            plan.budget(budget);
            if (full.failure() == null && !budget.fallsBack() && !settled && budget.patches() > probe) {
                // A share of the rest first: a model of those that plainly cannot win stops the learning there.
                int check = plan.trains() ? Math.max(probe, (int) Math.round(budget.patches() * EARLY_SHARE)) : probe;
                BucketPhases.PhaseResult rest = phases.tracePatches(patches, probe, check, plan.observer(), traced, null);
                full = new BucketPhases.PhaseResult(full.stats().plus(rest.stats()), rest.failure());
                boolean lost = false;
                if (full.failure() == null && check > probe && check < budget.patches() && !phases.stopped()) {
                    long c0 = System.nanoTime();
                    try {
                        lost = plan.learner().cannotWin(s);
                        int aimed = lost ? 0 : Math.min(Math.min(plan.aimedCap(), patches.size()),
                            plan.learner().aimPatches(s, budget));
                        if (aimed > budget.patches()) {
                            budget = budget.grownTo(aimed);
                            plan.budget(budget);
                        }
                        checkNanos += System.nanoTime() - c0;
                    } catch (Exception | LinkageError e) {
                        session.learned(full.stats(), 0, null);
                        return e;
                    }
                }
                if (full.failure() == null && !lost && check < budget.patches()) {
                    rest = phases.tracePatches(patches, check, budget.patches(), plan.observer(), traced, null);
                    full = new BucketPhases.PhaseResult(full.stats().plus(rest.stats()), rest.failure());
                }
            }
        }
        if (full.failure() != null || phases.stopped()) {
            session.learned(full.stats(), 0, null);
            return full.failure();
        }
        long t0 = System.nanoTime();
        PolicyFactory learned;
        if (budget.fallsBack()) {
            UI.printInfo(Module.BCKT, "lass: learning would not pay for itself here: the buckets render with the rule");
            learned = Policies.factory("contrast", plan.rule());
        } else {
            try {
                UI.printInfo(Module.BCKT, "lass: learning from %d full-depth patches ...", full.stats().buckets());
                learned = plan.learner().learn(s);
            } catch (Exception | LinkageError e) {
                session.learned(full.stats(), System.nanoTime() - t0, null);
                return e;
            }
        }
        // The early check trained and matched too: its time is the learning's.
        long learnNanos = System.nanoTime() - t0 + checkNanos;
        WaveControl control = budget.fallsBack() ? null : plan.learner().waves();
        if (control != null && session.probes() != null) {
            return WavePhase.render(control, full.stats(), learnNanos, phases, traced);
        }
        BucketPhases.PhaseResult adaptive = phases.runPhase(phases.allBuckets(), learned, traced);
        session.learned(full.stats(), learnNanos, adaptive.stats());
        return adaptive.failure();
    }

    private static List<BucketGeometry> geometries(List<Patch> patches, int n) {
        List<BucketGeometry> geometries = new ArrayList<>();
        for (int p = 0; p < n; p++) {
            geometries.add(patches.get(p).geometry());
        }
        return geometries;
    }
}
