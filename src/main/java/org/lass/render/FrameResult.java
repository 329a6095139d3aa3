package org.lass.render;

import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.lass.learning.FrameCarry;
import org.lass.learning.InRenderLearning;
import org.lass.learning.LearnBudget;
import org.lass.learning.LearnPatches;
import org.lass.learning.LearnPlan;
import org.lass.learning.LearningOutcome;
import org.lass.learning.QualityMatch;
import org.lass.learning.QualityTarget;
import org.lass.learning.ReusedAim;
import org.lass.model.RefineClassifier;
import org.lass.sampling.PhaseStats;
import org.lass.sampling.QualityProbes;
import org.lass.sampling.RenderCounters;
import org.lass.sampling.RenderSession;
import org.lass.sampling.SamplerSettings;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderStats;
import org.lass.scene.SceneSettings;
import org.lass.training.LoadedData;
import org.lass.training.RenderDefaults;
import org.lass.training.Trainer;

/**
 * Describes one rendered frame as a {@link RenderResult}: the session's figures (policy, grid
 * samples, nodes per level), a learning render's phases ({@link FrameLearning}), a render to a
 * quality's estimate, and Sunflow's counters; it reads, it writes nothing.
 */
final class FrameResult {
    private FrameResult() {
    }

    /** What the render produced, from Sunflow's counters and the parts already described. */
    static RenderResult of(LoadedScene scene, RenderStats stats, RenderResult.Session described,
                           RenderResult.Reference reference, RenderResult.Files files) {
        SceneSettings s = stats.settings();
        return new RenderResult(null, scene.file().toString(), s.width(), s.height(), s.sampler(), s.aaMin(),
            s.aaMax(), s.filter(), new RenderResult.Samples(stats.primarySamplesPerPixel(), stats.eyeRays(),
            stats.shadowRays(), stats.reflectionRays(), stats.glossyRays(), stats.refractionRays(), stats.totalRays()),
            stats.wallTimeNanos(), described, reference, files);
    }

    /** The session's figures with a training render's dump figures. */
    static RenderResult.Session withDump(RenderResult.Session s, RenderResult.DumpedInstances dump) {
        return new RenderResult.Session(s.policy(), s.model(), s.cutoff(), s.oracleRule(), s.gridSamplesPerPixel(),
            s.learning(), s.levels(), s.minDepth(), s.maxDepth(), s.policyShare(), s.oracleLookAheadSamples(),
            s.inexactOracle(), s.nonFiniteSamples(), dump, s.stored());
    }

    /** The session's figures with what the model store gave or took ({@code --store}). */
    static RenderResult.Session withStored(RenderResult.Session s, RenderResult.Stored stored) {
        return new RenderResult.Session(s.policy(), s.model(), s.cutoff(), s.oracleRule(), s.gridSamplesPerPixel(),
            s.learning(), s.levels(), s.minDepth(), s.maxDepth(), s.policyShare(), s.oracleLookAheadSamples(),
            s.inexactOracle(), s.nonFiniteSamples(), s.trainingDump(), stored);
    }

    /** The session's figures with {@code learning}'s. */
    static RenderResult.Session withLearning(RenderResult.Session s, RenderResult.Learning learning) {
        return new RenderResult.Session(s.policy(), s.model(), s.cutoff(), s.oracleRule(), s.gridSamplesPerPixel(),
            learning, s.levels(), s.minDepth(), s.maxDepth(), s.policyShare(), s.oracleLookAheadSamples(),
            s.inexactOracle(), s.nonFiniteSamples(), s.trainingDump(), s.stored());
    }

    /**
     * A later frame of {@code -anim} that rendered with {@code carry} and traced no patch: its outcome,
     * no patches, its buckets and, to a quality, its waves and what its probes measured.
     */
    static RenderResult.Learning carried(RenderSession session, FrameCarry carry, ReusedAim aim, double endRatio,
                                         boolean misjudged) {
        SamplerSettings s = session.settings();
        PhaseStats adaptive = session.adaptivePhase();
        RenderResult.Buckets buckets = adaptive == null ? null : new RenderResult.Buckets(adaptive.buckets(),
            adaptive.seconds(), adaptive.samplesPerPixel(s));
        RenderResult.Quality quality = null;
        QualityProbes.Totals t = session.probes() == null ? null : session.probes().totals();
        if (aim != null && t != null && t.buckets() > 0) {
            QualityProbes.Estimate e = QualityProbes.estimate(t, QualityTarget.CONFIDENCE);
            String waves = aim.log().replace("contrast x", "contrast " + SummaryText.trimmed(s.contrast) + " x");
            quality = new RenderResult.Quality(carry.quality(), carry.ruleFallback() ? "Sunflow's rule" : "the model",
                waves, e.psnr(), e.lowerPsnr(), e.upperPsnr(), e.confidence(), t.drawn(), t.traced(),
                e.lowerPsnr() >= carry.quality(), aim.cheapest());
        }
        RenderResult.Outcome outcome = carry.ruleFallback() ? RenderResult.Outcome.RULE_BY_MATCH
            : RenderResult.Outcome.LEARNED;
        RenderResult.Reuse reuse = new RenderResult.Reuse(carry.frame(), false, 0,
            aim == null ? Double.NaN : aim.startRatio(), endRatio, misjudged);
        return new RenderResult.Learning(outcome, s.contrast, null, new RenderResult.Patches(0, LearnPatches.SIDE, 0, 0,
            0), null, null, false, 0, null, buckets, quality, reuse);
    }

    /** A later frame's own learning figures when it re-matched the model of {@code fromFrame} on its own patches. */
    static RenderResult.Learning rematched(RenderResult.Learning own, int fromFrame) {
        RenderResult.Patches p = own.patches();
        double samples = p == null ? 0 : p.samplesPerPixel() * p.imageShare();
        return own.withReuse(new RenderResult.Reuse(fromFrame, true, samples, Double.NaN, Double.NaN, false));
    }

    /**
     * The session's figures: policy, grid samples, nodes per level and, when {@code learning} is
     * given (the frame learned or matched), its phases.
     */
    static RenderResult.Session session(RenderSession session, FrameLearning learning, RefineClassifier backend,
                                        double cutoff, LabelKind label, double threshold, LabelRule rule,
                                        boolean inexactOracle) {
        RenderCounters c = session.counters();
        SamplerSettings s = session.settings();
        RenderResult.Learning learningFigures = learning == null ? null : learning(session, learning, s);
        java.util.List<RenderResult.Level> levels = new java.util.ArrayList<>();
        for (int i = 0; i < c.levels(); i++) {
            levels.add(new RenderResult.Level(c.topLevel + i, c.nodesRefined[i], c.nodesVisited[i]));
        }
        RenderResult.OracleRule oracle = session.policyName().equals("oracle")
            ? new RenderResult.OracleRule(label.id(), threshold, rule.levelScale()) : null;
        return new RenderResult.Session(session.policyName(), backend == null ? null : backend.describe(), cutoff, oracle,
            session.primarySamplesPerPixel(), learningFigures, levels, s.minDepth, s.maxDepth, session.policyShare(),
            c.fullDepthSamples, inexactOracle, c.nonFiniteSamples, null, null);
    }

    /** The split of a {@code --learn} render: full-depth patches, training, the buckets. */
    private static RenderResult.Learning learning(RenderSession session, FrameLearning frame, SamplerSettings s) {
        LearningOutcome learning = frame.inRender().outcome();
        Trainer.FixedTraining learned = frame.learned();
        QualityMatch.Match quality = frame.quality();
        PhaseStats full = session.fullDepthPhase();
        PhaseStats adaptive = session.adaptivePhase();
        LearnBudget.Estimate budget = LearnPlan.budgetOf(session);
        double pixels = (double) s.imageWidth * s.imageHeight;
        RenderResult.Budget probe = budget == null ? null : new RenderResult.Budget(budget.probed(),
            budget.ruleSamples() / (double) Math.max(1, budget.fullSamples()),
            budget.oracleSamples() / (double) Math.max(1, budget.fullSamples()), budget.possibleSaving() / pixels,
            budget.costPerPatch(), budget.fixedCost(), budget.patches(), budget.given(), budget.bought());
        RenderResult.Patches patches = full == null ? null : new RenderResult.Patches(full.buckets(), LearnPatches.SIDE,
            full.pixels() / pixels, full.seconds(), full.samplesPerPixel(s));
        RenderResult.Training training = null;
        if (learned != null) {
            LoadedData d = learned.data();
            training = new RenderResult.Training(session.learnNanos() / 1e9, learned.trainMillis() / 1e3,
                learning.compileNanos() / 1e9, frame.model().info().provenance().classifierText(),
                d.data().numInstances(), d.totalNo() + d.totalYes(), d.totalYes(),
                learned.constant() ? learned.warnings().get(0) : null);
        }
        RenderResult.Match match = null;
        boolean uninformative = false;
        if (learned != null || frame.matchOnly()) {
            if (quality != null) {
                QualityMatch.Cost c = quality.cost();
                QualityMatch.Cost ref = quality.reference();
                match = new RenderResult.Match(quality.cutoff(), frame.model().labels().cutoffSpread(),
                    learning.matchNanos() / 1e9, quality.evaluated(), learning.heldOut(), c.squaredError(),
                    ref.squaredError(), quality.reached(), learning.slack(), learning.matchConfidence(),
                    c.samples() / (double) Math.max(1, ref.samples()), learning.lostEarly());
            }
            uninformative = learning.uninformative();
        }
        RenderResult.Cost cost = budget == null || full == null ? null : new RenderResult.Cost(
            budget.costPerPatch() * full.buckets() / pixels, full.seconds(), session.learnNanos() / 1e9);
        RenderResult.Buckets buckets = adaptive == null ? null : new RenderResult.Buckets(adaptive.buckets(),
            adaptive.seconds(), adaptive.samplesPerPixel(s));
        RenderResult.Outcome outcome = budget != null && budget.fallsBack() ? RenderResult.Outcome.RULE_BY_PROBE
            : frame.ruleFallback() ? RenderResult.Outcome.RULE_BY_MATCH : RenderResult.Outcome.LEARNED;
        return new RenderResult.Learning(outcome, s.contrast, probe, patches, training, match, uninformative,
            learning.matchBuckets(), cost, buckets, quality(session, frame.inRender()), null,
            cutoffCheck(learning.storedCheck()));
    }

    /** A given cutoff's check on the probe's patches as the typed result gives it, or null for none. */
    static RenderResult.CutoffCheck cutoffCheck(org.lass.learning.StoredCutoff.Check c) {
        return c == null ? null : new RenderResult.CutoffCheck(c.cutoff(), c.patches(), c.error(), c.ruleError(),
            c.lowerRatio(), c.sampleRatio(), c.kept());
    }

    /**
     * A render to a PSNR: what it chose, and what its probes measured of the whole image (on the driver
     * of {@code lass spark --quality}, the probes its tasks sent back); null otherwise.
     */
    static RenderResult.Quality quality(RenderSession session, InRenderLearning learning) {
        QualityTarget.Choice c = learning.outcome().target();
        QualityProbes probes = session.probes();
        QualityProbes.Totals t = probes == null ? null : probes.totals();
        if (c == null || t == null || t.buckets() == 0) {
            return null;
        }
        QualityProbes.Estimate e = QualityProbes.estimate(t, QualityTarget.CONFIDENCE);
        String waves = learning.waveLog() == null ? "" : learning.waveLog().replace("contrast x",
            "contrast " + SummaryText.trimmed(session.settings().contrast) + " x");
        String policy = switch (c.kind()) {
            case LEARNED -> "the model";
            case RULE -> "Sunflow's rule";
            case FULL -> "full depth: neither the model nor the rule meets the target on the held-out patches";
        };
        return new RenderResult.Quality(c.target(), policy, waves, e.psnr(), e.lowerPsnr(), e.upperPsnr(), e.confidence(),
            t.drawn(), t.traced(), e.lowerPsnr() >= c.target(), Boolean.TRUE.equals(learning.wavesAtCheapest()));
    }
}
