package org.lass.render;

import java.io.IOException;
import java.nio.file.Path;
import java.util.Locale;

import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.image.ImageBuffer;
import org.lass.image.ImageIo;
import org.lass.model.ModelFile;
import org.lass.model.ModelFileException;
import org.lass.model.RefineClassifier;
import org.lass.sampling.SamplerSettings;
import org.lass.scene.SceneSettings;
import org.lass.training.RenderDefaults;

/**
 * The files a render reads besides the scene, loaded and checked against it: a given model
 * ({@code --adaptive}: it must fit the grid and the labels asked for; its back end and cutoff),
 * and the reference image.
 *
 * @param cutoff the cutoff the model refines at: the job's, else the model's own, else the default
 */
record GivenModel(ModelFile model, RefineClassifier backend, double cutoff) {
    /** Loads the job's model and checks it against the grid, the feature set and the labels asked for. */
    static GivenModel load(JobValues v, SamplerSettings grid, FeatureSet featureSet, LabelKind label, double cutoff)
        throws IOException {
        ModelFile model = ModelFile.load(v.givenModel);
        model.checkFits(grid.minDepth, grid.maxDepth, featureSet, v.labels.label() == null ? null : label,
            v.labels.threshold());
        boolean compiled = v.backendChoice != Backend.WEKA;
        RefineClassifier backend;
        try {
            backend = model.backend(compiled);
        } catch (RuntimeException e) {
            // A classifier whose structure does not fit its header (a damaged or hand-made file).
            throw new ModelFileException("model file " + v.givenModel + " cannot be queried: "
                + (e.getMessage() == null ? e.toString() : e.getMessage()));
        }
        if (v.backendChoice == Backend.COMPILED && !backend.describe().toLowerCase(Locale.ROOT).contains("compiled")
            && !backend.describe().toLowerCase(Locale.ROOT).contains("constant")) {
            throw new UsageException("--backend compiled needs a J48, REPTree, RandomForest or AdditiveRegression"
                + " (over REPTrees) model; " + v.givenModel + " holds "
                + model.info().provenance().classifierClass());
        }
        return new GivenModel(model, backend, cutoff(model, backend, v.givenCutoff, cutoff));
    }

    /**
     * The cutoff a model refines at: {@code givenCutoff} when given, else the model's own, else
     * {@code cutoff} (a score model's default is its threshold).
     */
    static double cutoff(ModelFile model, RefineClassifier backend, Double givenCutoff, double cutoff) {
        if (backend.predictsScore()) {
            return givenCutoff != null ? givenCutoff : model.labels().cutoff() != null ? model.labels().cutoff()
                : model.labels().threshold() != null ? model.labels().threshold() : RenderDefaults.THRESHOLD;
        } else if (givenCutoff == null && model.labels().cutoff() != null) {
            return model.labels().cutoff();
        }
        Checks.requireProbabilityCutoff(cutoff);
        return cutoff;
    }

    /** The reference image, which must be the render's size (refused from its header, before its pixels are decoded). */
    static ImageBuffer reference(Path file, SceneSettings settings) throws IOException {
        int[] size = ImageIo.size(file);
        if (size != null && (size[0] != settings.width() || size[1] != settings.height())) {
            throw new UsageException("reference " + file + " is " + size[0] + "x" + size[1]
                + ", the render is " + settings.width() + "x" + settings.height());
        }
        ImageBuffer image = ImageIo.readBuffer(file);
        if (image.width() != settings.width() || image.height() != settings.height()) {
            throw new UsageException("reference " + file + " is " + image.width() + "x"
                + image.height() + ", the render is " + settings.width() + "x" + settings.height());
        }
        return image;
    }
}
