package org.lass.render;

import java.io.Serializable;
import java.nio.file.Path;

import org.lass.sampling.Policies;

/**
 * How a render decides where to refine: one of six, so a combination that makes no sense (a cutoff
 * for Sunflow's sampler, a match without a model) cannot be written down. Values are checked when
 * the job runs, with the command line's messages.
 */
public sealed interface PolicyChoice extends Serializable {
    /** Whether the render needs lass's sampler. */
    default boolean usesLassSampler() {
        return !(this instanceof Stock);
    }

    /** Sunflow's own image sampler (the scene's, or {@link ImageSettings#sampler}). */
    record Stock() implements PolicyChoice {
        private static final long serialVersionUID = 1L;
    }

    /** One of lass's built-in policies: full, contrast or oracle ({@code --policy}). */
    record BuiltIn(Policies policy) implements PolicyChoice {
        private static final long serialVersionUID = 1L;
    }

    /**
     * A model file's learned policy ({@code --adaptive}); {@code cutoff} null for the model's own
     * (else {@code RenderDefaults.CUTOFF}). {@code model} may be null only in a Spark task's
     * template, where each task puts in its own copy.
     */
    record Learned(Path model, Double cutoff, Backend backend) implements PolicyChoice {
        private static final long serialVersionUID = 1L;

        /** The same policy over another copy of the model. */
        public Learned withModel(Path file) {
            return new Learned(file, cutoff, backend);
        }
    }

    /**
     * A given model whose cutoff this render sets ({@code --adaptive --match}); {@code share} null
     * for the default; {@code quality} a PSNR to render to ({@code --quality}), or null to match
     * Sunflow's rule.
     */
    record Match(Path model, Double share, Backend backend, Double quality) implements PolicyChoice {
        private static final long serialVersionUID = 1L;

        public Match(Path model, Double share, Backend backend) {
            this(model, share, backend, null);
        }

        /** The same match over another copy of the model. */
        public Match withModel(Path file) {
            return new Match(file, share, backend, quality);
        }
    }

    /** Render at full depth, train and write {@code model} ({@code --train}); {@code cutoff} sets the report's headline figures. */
    record Train(Path model, Double cutoff) implements PolicyChoice {
        private static final long serialVersionUID = 1L;
    }

    /**
     * Learn inside the render ({@code --learn}); {@code cutoff} null for the matched one, {@code
     * share} null for the default; {@code quality} a PSNR to render to ({@code --quality}), or null
     * to match Sunflow's rule.
     */
    record Learn(Double cutoff, Double share, Backend backend, Double quality) implements PolicyChoice {
        private static final long serialVersionUID = 1L;

        public Learn(Double cutoff, Double share, Backend backend) {
            this(cutoff, share, backend, null);
        }
    }
}
