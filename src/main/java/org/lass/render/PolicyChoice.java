package org.lass.render;

import java.io.Serializable;
import java.nio.file.Path;

import org.lass.sampling.Policies;
import org.lass.sampling.RenderSession;

/**
 * How a render decides where to refine: one of seven, so a combination that makes no sense (a cutoff
 * for Sunflow's sampler, a match without a model) cannot be written down. Values are checked when
 * the job runs, with the command line's messages.
 */
public sealed interface PolicyChoice extends Serializable {
    /** Whether the render needs lass's sampler. */
    default boolean usesLassSampler() {
        return !(this instanceof Stock);
    }

    /**
     * This policy rendering to {@code quality} dB ({@code --quality}; null: to Sunflow's rule, as
     * without the flag), by render's rule: {@code --learn} and a model's match take the target, a
     * model's learned policy becomes its match ({@code --adaptive MODEL --quality}), Sunflow's own
     * sampler becomes {@code --learn} ({@code --quality} alone); a built-in policy and a training
     * render take none. The value itself is checked when the job runs ({@link Checks#requireQuality}).
     *
     * @throws UsageException for a policy that takes no target, or a model's cutoff beside one
     */
    default PolicyChoice withQuality(Double quality) {
        if (this instanceof Learn l) {
            return new Learn(l.cutoff(), l.share(), l.backend(), quality);
        }
        if (this instanceof Match m) {
            return new Match(m.model(), m.share(), m.backend(), quality);
        }
        if (quality == null) {
            return this;
        }
        if (this instanceof Learned l) {
            if (l.cutoff() != null) {
                throw new UsageException("--quality sets the cutoff: give --quality or --cutoff, not both");
            }
            return new Match(l.model(), null, l.backend(), quality);
        }
        if (this instanceof Stock) {
            return new Learn(null, null, null, quality);
        }
        throw new UsageException("--quality learns or matches a model: use it alone, with --learn or with --adaptive"
            + " MODEL, not with --" + (this instanceof Train ? "train" : "policy"));
    }

    /** The PSNR this policy renders to ({@code --quality}), or null. */
    default Double quality() {
        return this instanceof Learn l ? l.quality() : this instanceof Match m ? m.quality() : null;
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
     * A session the caller made, rendered as it is: its policy, observers and replay store (the
     * bench's recording pass, its replays and the models it sweeps). In-process only: it renders one
     * frame, writes nothing and does not travel to Spark's tasks; the job's labels name an oracle
     * session's rule in the result ({@link PreparedRender}).
     */
    record Prepared(RenderSession session) implements PolicyChoice {
        private static final long serialVersionUID = 1L;

        public Prepared {
            java.util.Objects.requireNonNull(session, "session");
        }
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
