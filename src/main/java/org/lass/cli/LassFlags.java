package org.lass.cli;

import java.nio.file.Path;
import org.lass.features.FeatureSet;
import org.lass.flags.Converters;
import org.lass.flags.CutoffFlag;
import org.lass.flags.LabelFlags;
import org.lass.flags.PolicyFlags;
import org.lass.flags.QualityFlag;
import org.lass.flags.ReferenceFlag;
import org.lass.flags.TrainingFlags;
import org.lass.learning.LearnBudget;
import org.lass.learning.LearnPatches;
import org.lass.model.ModelTarget;
import org.lass.render.Backend;
import org.lass.render.LabelSettings;
import org.lass.render.Outputs;
import org.lass.render.PolicyChoice;
import org.lass.render.RenderJob;
import org.lass.render.TrainingSettings;
import org.lass.render.UsageException;
import org.lass.training.RenderDefaults;
import picocli.CommandLine.ArgGroup;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * lass's own flags of {@code lass render}: which refine policy, training, adaptive rendering with a
 * model, heatmaps and error against a reference. Sunflow's flags live in {@link RenderFlags}. The
 * flags other commands take too are the shared mixins of {@code org.lass.flags} ({@link PolicyFlags},
 * {@link LabelFlags}, {@link TrainingFlags}, {@link CutoffFlag}, {@link ReferenceFlag}, {@link QualityFlag}), each
 * declared there once; this class holds render's own and the translation into a {@link RenderJob}.
 */
public final class LassFlags {
    /** How the render decides: a built-in policy, training, a model, or learning in the render; at most one. */
    @ArgGroup(exclusive = true, multiplicity = "0..1")
    PolicyFlags mode = new PolicyFlags();

    /** --threshold and --label, shared with the preview. */
    @Mixin
    LabelFlags labels = new LabelFlags();

    @Option(names = "--level-scale", paramLabel = "F",
        description = "Label threshold's factor per level: a node at level k needs refinement when its score exceeds "
            + "T*F^k (1: the paper's one threshold; 2: Sunflow's doubling per level). Default: " + RenderDefaults.LEVEL_SCALE
            + ".")
    Double levelScale;

    /** --classifier, --arff, --folds, --seed, --balance, --max-instances, --select, shared with lass train. */
    @Mixin
    TrainingFlags training = new TrainingFlags();

    @Option(names = "--target", paramLabel = "WHAT", converter = Converters.TargetName.class,
        description = "With --train or --learn: what the model predicts, class (refine yes/no) or score (the label score, a "
            + "regression; refine when it exceeds a threshold). Default: " + RenderDefaults.TARGET_NAME + ".")
    ModelTarget target;

    @Option(names = "--features", paramLabel = "SET", converter = Converters.Features.class,
        description = "With --train or --learn: paper (level and corner colours), extended (plus instance, shader, "
            + "normals, contrast, alpha) or context (plus the neighbourhood). Default: " + RenderDefaults.FEATURES_NAME + ".")
    FeatureSet features;

    @Option(names = "--learn-share", paramLabel = "F",
        description = "With --learn (or --adaptive --match): share of the image's pixels traced at full depth first, in "
            + LearnPatches.SIDE + "x" + LearnPatches.SIDE + "-pixel patches spread over the image, in (0, 1): half train,"
            + " half set the cutoff. Default: up to " + LearnPatches.DEFAULT_SHARE + " (" + LearnPatches.MIN_PATCHES + " to "
            + LearnPatches.MAX_PATCHES + " patches), as many as a probe of " + LearnBudget.PROBE + " finds the learning pays"
            + " for against Sunflow's rule, or none (the rule renders every bucket); with --learn, more (up to "
            + LearnPatches.MAX_AIMED_PATCHES + ") where the match's bound would cost more "
            + "than the patches that narrow it, as on large images.")
    Double learnShare;

    @Option(names = "--match", description = "With --adaptive: set the model's cutoff in this render, as --learn does "
        + "without training: full-depth patches first (--learn-share), the cutoff with fewest samples whose error there "
        + "stays within Sunflow's contrast rule's, then every bucket. For a model made on another scene, view or size. "
        + "A model saved with a cutoff keeps it unless the probe's full-depth patches show it misjudges this image.")
    boolean match;

    /** --quality, shared with the preview. */
    @Mixin
    QualityFlag qualityFlag = new QualityFlag();

    @Option(names = "--save-model", paramLabel = "MODEL",
        description = "With --learn: write the trained model (a lass model file, for --adaptive).")
    Path saveModel;

    @Option(names = "--store", paramLabel = "DIR",
        description = "With --learn or --quality: keep learned models in DIR (made when missing), keyed by the scene's"
            + " set (every file it reads, its camera and frame aside) and the settings a model depends on (aa, filter,"
            + " samples, label, features, classifier, target). A later render of the same set and settings, from any"
            + " camera or at any size, renders with the stored model, no training: with --learn at the stored cutoff"
            + " once the probe's 8 full-depth patches confirm it; else (the probe refuses it, or --learn-share or"
            + " --quality given) as --adaptive ENTRY --match (--quality) would, the match's full-depth patches"
            + " traced; with --cutoff at that cutoff. A miss learns and writes DIR/KEY.model after the render."
            + " Default: none.")
    Path store;

    /** --cutoff, shared with the preview and lass train. */
    @Mixin
    CutoffFlag cutoffFlag = new CutoffFlag();

    @Option(names = "--backend", paramLabel = "NAME", defaultValue = "auto", converter = Converters.BackendName.class,
        description = "With --adaptive or --learn: auto (Janino-compiled for J48, REPTree, random forests and boosted REPTrees, Weka "
            + "otherwise), weka or compiled. Default: ${DEFAULT-VALUE}.")
    Backend backend;

    @Option(names = "--heatmap", paramLabel = "FILE.png",
        description = "Write primary samples per pixel as a colour-mapped PNG with a legend (uses lass's sampler).")
    Path heatmap;

    /** --reference, shared with the preview. */
    @Mixin
    ReferenceFlag referenceFlag = new ReferenceFlag();

    @Option(names = "--preview", description = "Show the render in a live preview window.")
    boolean preview;

    /**
     * The policy, labels, training settings and files these flags ask for, with {@code sunflow}'s
     * scene, image and frames: a {@link RenderJob}. Combinations the job's types cannot hold (a
     * cutoff without a model, --match without --adaptive) are refused here, with the same messages
     * as before; values are checked when the job runs.
     */
    RenderJob toJob(RenderFlags sunflow) {
        PolicyFlags m = mode;
        Double cutoff = cutoffFlag.cutoff;
        Double quality = qualityFlag.quality;
        qualityFlag.requireBeside(m, cutoff);
        if (match && m.adaptive == null) {
            throw new UsageException("--match needs --adaptive MODEL (--learn matches its own model)");
        }
        if (match && cutoff != null) {
            throw new UsageException("--match sets the cutoff: give --match or --cutoff, not both");
        }
        if (!m.learn && !match && quality == null && learnShare != null) {
            throw new UsageException("--learn-share needs --learn or --adaptive MODEL --match");
        }
        cutoffFlag.requireBeside(m);
        boolean learn = m.learn || quality != null && m.adaptive == null;
        boolean matching = match || quality != null && m.adaptive != null;
        PolicyChoice policy;
        if (m.train != null) {
            policy = new PolicyChoice.Train(m.train, cutoff);
        } else if (learn) {
            policy = new PolicyChoice.Learn(cutoff, learnShare, backend, quality);
        } else if (m.adaptive != null) {
            policy = matching ? new PolicyChoice.Match(m.adaptive, learnShare, backend, quality)
                : new PolicyChoice.Learned(m.adaptive, cutoff, backend);
        } else if (m.policy != null) {
            policy = new PolicyChoice.BuiltIn(m.policy.requireBuiltIn());
        } else {
            policy = new PolicyChoice.Stock();
        }
        int[] a = sunflow.anim;
        RenderJob.Frames frames = a == null ? null : new RenderJob.Frames(a[a.length - 2], a[a.length - 1]);
        return new RenderJob(sunflow.scene, frames, sunflow.toImageSettings(), policy,
            new LabelSettings(labels.label, labels.threshold, levelScale),
            new TrainingSettings(training.classifier, training.folds, training.seed, training.balance,
                training.maxInstances, training.selecting(), target, features),
            new Outputs(sunflow.output, heatmap, referenceFlag.reference, saveModel, training.arff, store));
    }

    /** Whether any flag needs lass's own sampler. */
    boolean usesLassSampler() {
        return mode.policy != null || mode.train != null || mode.adaptive != null || mode.learn || qualityFlag.quality != null
            || heatmap != null;
    }
}
