package org.lass.sampling;

import java.util.Objects;

/**
 * The policy a wave control ({@code learning.WaveControl}) sets for one wave, with what it is: the model at a cutoff, Sunflow's
 * rule at a scale of the render's contrast, or full depth. A local render only creates policies from
 * it; a distributed render ({@code lass spark --quality}) sends the kind and the setting to its
 * tasks, which build the same policy from their own copy of the model.
 *
 * @param kind which family renders the wave
 * @param setting the model's cutoff (LEARNED), the rule's contrast scale (RULE), NaN (FULL)
 * @param factory the wave's policies
 */
public record WavePolicy(Kind kind, double setting, PolicyFactory factory) implements PolicyFactory {
    /** Which policy renders the buckets after a learning's patches (what a quality target chooses). */
    public enum Kind {
        LEARNED, RULE, FULL
    }

    public WavePolicy {
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(factory, "factory");
        if (kind == Kind.FULL != Double.isNaN(setting)) {
            throw new IllegalArgumentException("a setting exactly when the wave is not at full depth: " + kind + " "
                + setting);
        }
    }

    /** Full depth. */
    public static WavePolicy full() {
        return new WavePolicy(Kind.FULL, Double.NaN, s -> new FullPolicy());
    }

    /** Sunflow's rule at {@code scale} times the render's contrast threshold ({@link ContrastPolicy#scaled}). */
    public static WavePolicy rule(double scale) {
        return new WavePolicy(Kind.RULE, scale, ContrastPolicy.scaled(scale));
    }

    /** The model's policy {@code model}, refining at {@code cutoff}. */
    public static WavePolicy learned(double cutoff, PolicyFactory model) {
        return new WavePolicy(Kind.LEARNED, cutoff, model);
    }

    @Override
    public RefinePolicy create(SamplerSettings settings) {
        return factory.create(settings);
    }
}
