package org.lass.render;

import java.nio.file.Files;
import java.nio.file.Path;

import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.features.LabelRule;
import org.lass.learning.LearnPatches;
import org.lass.model.ModelTarget;
import org.lass.sampling.LassSampler;
import org.lass.sampling.Policies;
import org.lass.training.RenderDefaults;
import org.lass.training.TrainerOptions;

/**
 * A {@link RenderJob}'s values checked once, before the scene is loaded, with the command line's
 * messages, and completed with their defaults ({@link RenderDefaults}): the one checker of a job.
 * Also the job's share of the memory estimate.
 */
final class JobValues {
    final RenderJob job;
    final Outputs out;
    final LabelSettings labels;
    final TrainingSettings training;
    /** The policy's parts, null (or false) where the policy has none. */
    final Policies builtIn;
    final Path trainModel;
    final Path givenModel;
    final boolean learnMode;
    final boolean match;
    final Double givenCutoff;
    final Double givenShare;
    /** The PSNR to render to ({@code --quality}), or null. */
    final Double quality;
    final Backend backendChoice;
    /** The label and its rule. */
    final LabelKind label;
    final double threshold;
    final LabelRule rule;
    /** The feature set asked for ({@link RenderDefaults#FEATURES} when learning; null: a given model's own). */
    final FeatureSet featureSet;
    /** The cutoff before a model or the match sets its own. */
    final double cutoff;
    final ModelTarget target;
    /** The trainer's settings when the render trains, else null. */
    final TrainerOptions trainerOptions;
    final double learnShare;
    /** The model store's folder ({@code --store}), or null. */
    final Path store;

    JobValues(RenderJob job) {
        this.job = job;

        this.out = job.outputs();
        this.labels = job.labels();
        this.training = job.training();
        PolicyChoice p = job.policy();
        builtIn = p instanceof PolicyChoice.BuiltIn b ? b.policy() : null;
        trainModel = p instanceof PolicyChoice.Train t ? t.model() : null;
        givenModel = p instanceof PolicyChoice.Learned l ? l.model() : p instanceof PolicyChoice.Match m ? m.model() : null;
        learnMode = p instanceof PolicyChoice.Learn;
        match = p instanceof PolicyChoice.Match;
        givenCutoff = p instanceof PolicyChoice.Learned l ? l.cutoff() : p instanceof PolicyChoice.Train t ? t.cutoff()
            : p instanceof PolicyChoice.Learn l ? l.cutoff() : null;
        givenShare = p instanceof PolicyChoice.Learn l ? l.share() : p instanceof PolicyChoice.Match m ? m.share() : null;
        quality = p instanceof PolicyChoice.Learn l ? l.quality() : p instanceof PolicyChoice.Match m ? m.quality() : null;
        Checks.requireQuality(quality);
        if (quality != null && givenCutoff != null) {
            throw new UsageException("--quality sets the cutoff: give --quality or --cutoff, not both");
        }
        Backend b = p instanceof PolicyChoice.Learned l ? l.backend() : p instanceof PolicyChoice.Match m ? m.backend()
            : p instanceof PolicyChoice.Learn l ? l.backend() : null;
        backendChoice = b == null ? Backend.AUTO : b;
    
        if (match && givenModel == null) {
            throw new UsageException("--match needs --adaptive MODEL (--learn matches its own model)");
        }
        if (match && givenCutoff != null) {
            throw new UsageException("--match sets the cutoff: give --match or --cutoff, not both");
        }
        if (!learnMode && !match && givenShare != null) {
            throw new UsageException("--learn-share needs --learn or --adaptive MODEL --match");
        }
        if (!learnMode && !match && out.savedModel() != null) {
            throw new UsageException("--save-model needs --learn or --adaptive MODEL --match (--train writes its model"
                + " itself)");
        }
        if (givenShare != null && !(givenShare > 0 && givenShare < 1)) {
            throw new UsageException("--learn-share must be in (0, 1), got " + givenShare);
        }
        double learnShare = givenShare == null ? LearnPatches.DEFAULT_SHARE : givenShare;
        if (job.usesLassSampler() && job.image().sampler() != null && !LassSampler.NAME.equals(job.image().sampler())) {
            throw new UsageException("-sampler " + job.image().sampler() + " conflicts with lass's flags, which use the "
                + LassSampler.NAME + " sampler");
        }
        LabelKind label = labels.label() == null ? RenderDefaults.LABEL : labels.label();
        double threshold = labels.threshold() != null ? labels.threshold() : learnMode ? RenderDefaults.LEARN_THRESHOLD
            : RenderDefaults.THRESHOLD;
        Checks.requireThreshold(threshold);
        double scale = labels.levelScale() == null ? RenderDefaults.LEVEL_SCALE : labels.levelScale();
        LabelRule rule = Checks.parse(() -> new LabelRule(label, threshold, scale));
        FeatureSet featureSet = training.features();
        ModelTarget target = RenderDefaults.TARGET;
        TrainerOptions trainerOptions = null;
        Checks.requireCutoff(givenCutoff);
        if (givenCutoff != null && givenModel == null && trainModel == null && !learnMode) {
            throw new UsageException("--cutoff needs --adaptive MODEL or --learn (or --train, for the report's headline"
                + " figures)");
        }
        if (givenCutoff != null && trainModel != null) {
            Checks.requireTrainingCutoff(givenCutoff);
        }
        double cutoff = givenCutoff != null ? givenCutoff : learnMode ? RenderDefaults.LEARN_CUTOFF : RenderDefaults.CUTOFF;
        if (out.heatmap() != null) {
            Checks.requirePngTarget(out.heatmap(), "--heatmap");
        }
        if (out.reference() != null && !Files.isRegularFile(out.reference())) {
            throw new UsageException("reference image not found: " + out.reference());
        }
        TrainingSettings t = training;
        if (trainModel != null) {
            Checks.requireWritableTarget(trainModel, "--train");
            if (out.arff() != null) {
                Checks.requireWritableTarget(out.arff(), "--arff");
            }
            target = t.target() == null ? RenderDefaults.TARGET : t.target();
            trainerOptions = Checks.trainerOptions(t.classifier() != null ? t.classifier() : RenderDefaults.TRAIN_CLASSIFIER,
                t.folds(), t.seed(), t.maxInstances() == null ? RenderDefaults.TRAIN_MAX_INSTANCES : t.maxInstances(),
                t.balance(), t.selectJ48(), cutoff, target);
        } else if (learnMode) {
            target = t.target() == null ? RenderDefaults.TARGET : t.target();
            if (target == ModelTarget.CLASS) {
                Checks.requireProbabilityCutoff(cutoff);
            }
            if (target == ModelTarget.SCORE && givenCutoff == null) {
                cutoff = threshold;
            }
            // Checks classifier, balance and instance limit as training would; the cutoff here is the report's only.
            trainerOptions = Checks.trainerOptions(t.classifier() != null ? t.classifier() : RenderDefaults.LEARN_CLASSIFIER,
                t.folds(), t.seed(), t.maxInstances() == null ? RenderDefaults.LEARN_MAX_INSTANCES : t.maxInstances(),
                t.balance(), false, RenderDefaults.CUTOFF, target);
            featureSet = featureSet == null ? RenderDefaults.FEATURES : featureSet;
            if (out.savedModel() != null) {
                Checks.requireWritableTarget(out.savedModel(), "--save-model");
            }
        } else if (t.target() != null) {
            throw new UsageException("--target is a training option: use it with --train or --learn");
        }
        store = out.store();
        if (store != null) {
            Checks.requireStore(store, trainModel != null, givenModel != null, learnMode);
        }
        if (givenModel != null && !Files.isRegularFile(givenModel)) {
            throw new UsageException("model file not found: " + givenModel);
        }
        if (match && out.savedModel() != null) {
            Checks.requireWritableTarget(out.savedModel(), "--save-model");
        }
            this.label = label;
        this.threshold = threshold;
        this.rule = rule;
        this.featureSet = featureSet;
        this.cutoff = cutoff;
        this.target = target;
        this.trainerOptions = trainerOptions;
        this.learnShare = learnShare;
    }

    /** Bytes of one instance row held in memory: Weka's dense instance (values, weight, object headers). */
    static final int ROW_OVERHEAD_BYTES = 64;

    /**
     * Adds what lass's flags hold beside the image and the grids: the heatmap, the reference image,
     * and for training the buckets' instance rows waiting for their turn and the instances the trainer
     * keeps (at most twice {@code --max-instances}, each with the copies cross-validation makes).
     */
    void addTo(org.lass.scene.RenderBudget budget) {
        long pixels = budget.pixels();
        if (out.heatmap() != null && job.usesLassSampler()) {
            int scale = HeatmapScale.forWidth(budget.settings().width());
            budget.add("heatmap", pixels * (8 + 4L * scale * scale));
        }
        if (out.reference() != null) {
            budget.add("reference image", pixels * 36);
        }
        if (trainModel == null && !learnMode) {
            return;
        }
        FeatureSet fs = featureSet == null ? RenderDefaults.FEATURES : featureSet;
        long rowBytes = (FeatureSchema.of(fs).size() + 1) * 8L;
        double nodes = pixels * budget.nodesPerPixel();
        double bucketNodes = budget.bucketPixels() * budget.nodesPerPixel();
        // Rows of a bucket grow by doubling (up to twice their size); one per thread and as many waiting.
        budget.add("training rows of buckets", (long) (2 * budget.threads() * 2 * bucketNodes * rowBytes));
        long max = training.maxInstances() != null ? training.maxInstances() : learnMode ? RenderDefaults.LEARN_MAX_INSTANCES
            : RenderDefaults.TRAIN_MAX_INSTANCES;
        double kept = Math.min(2.0 * max, nodes);
        budget.add("training instances", (long) (2 * kept * (rowBytes + ROW_OVERHEAD_BYTES)));
    }
}
