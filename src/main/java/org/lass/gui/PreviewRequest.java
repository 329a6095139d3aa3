package org.lass.gui;

import java.nio.file.Path;
import java.util.Objects;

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
}
