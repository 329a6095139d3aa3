package org.lass.gui;

import java.nio.file.Path;
import java.util.Objects;

import org.lass.sampling.LassSampler;
import org.lass.scene.RenderOptions;

/**
 * One render the preview window runs: the scene, the policy and the overrides of the scene's own
 * settings ({@code null} keeps the scene's value).
 *
 * @param scene the scene file, or null while none is chosen (such a request cannot be rendered)
 * @param policy the refine policy
 * @param resolution width and height, or null
 * @param antiAliasing aa min and max depth, or null
 * @param threads render threads (0: one per core), or null
 */
public record PreviewRequest(Path scene, PolicyChoice policy, int[] resolution, int[] antiAliasing, Integer threads) {
    public PreviewRequest {
        Objects.requireNonNull(policy, "policy");
        if (resolution != null && resolution.length != 2) {
            throw new IllegalArgumentException("resolution needs width and height");
        }
        if (antiAliasing != null && antiAliasing.length != 2) {
            throw new IllegalArgumentException("anti-aliasing needs min and max depth");
        }
        resolution = resolution == null ? null : resolution.clone();
        antiAliasing = antiAliasing == null ? null : antiAliasing.clone();
    }

    /** The same settings on another scene. */
    public PreviewRequest withScene(Path other) {
        return new PreviewRequest(other, policy, resolution, antiAliasing, threads);
    }

    /** The overrides this request asks for, rendering with lass's sampler. */
    public RenderOptions renderOptions() {
        RenderOptions options = new RenderOptions().sampler(LassSampler.NAME);
        if (resolution != null) {
            options.resolution(resolution[0], resolution[1]);
        }
        if (antiAliasing != null) {
            options.antiAliasing(antiAliasing[0], antiAliasing[1]);
        }
        if (threads != null) {
            options.threads(threads);
        }
        return options;
    }
}
