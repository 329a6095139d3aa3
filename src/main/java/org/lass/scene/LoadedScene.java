package org.lass.scene;

import java.nio.file.Path;

import org.sunflow.SunflowAPI;

/**
 * A scene built and ready to render: the Sunflow API holding it, the file it came from and the
 * SHA-256 of that file's bytes (for model metadata).
 */
public final class LoadedScene {
    private final SunflowAPI api;
    private final Path file;
    private final String contentHash;
    private final int frame;
    private final boolean animated;
    private final SceneSet set;

    LoadedScene(SunflowAPI api, Path file, String contentHash, int frame, boolean animated, SceneSet set) {
        this.api = api;
        this.file = file;
        this.contentHash = contentHash;
        this.frame = frame;
        this.animated = animated;
        this.set = set;
    }

    /** The files the scene read (main file, includes, textures): what a model store keys it by. */
    public SceneSet set() {
        return set;
    }

    /** The frame number the scene was built at (Sunflow's {@code currentFrame()}). */
    public int frame() {
        return frame;
    }

    /** Whether building the scene read the frame number: a {@code .java} scene that can animate. */
    public boolean animated() {
        return animated;
    }

    /** The Sunflow API holding the scene (a subclass for {@code .java} scenes). */
    public SunflowAPI api() {
        return api;
    }

    /** The scene file as given to the loader. */
    public Path file() {
        return file;
    }

    /** Lower-case hex SHA-256 of the scene file's bytes (includes are not part of it). */
    public String contentHash() {
        return contentHash;
    }

    /** Applies the overrides (validated first), then updates Sunflow's options. */
    public LoadedScene apply(RenderOptions options) {
        options.applyTo(api);
        return this;
    }

    /** The settings the next render will use. */
    public SceneSettings settings() {
        return SceneSettings.read(api);
    }

    /** See {@link SceneSettings#usesOrderDependentCache}. */
    public boolean usesOrderDependentCache() {
        return SceneSettings.usesOrderDependentCache(api);
    }

    @Override
    public String toString() {
        return "LoadedScene(" + file + ")";
    }
}
