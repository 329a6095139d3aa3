package org.lass.sampling;

/** Makes one {@link RefinePolicy} per render thread. */
@FunctionalInterface
public interface PolicyFactory {
    RefinePolicy create(SamplerSettings settings);
}
