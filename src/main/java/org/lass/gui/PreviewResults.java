package org.lass.gui;

import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;

import org.lass.render.RenderResult;

/**
 * What the last render into each preview model left: its {@link RenderResult} (a render that ran
 * to its end, done or cancelled) and, for a complete lass render, what the inspector replays.
 * Written by the render thread, read from any thread.
 */
final class PreviewResults {
    private final Map<PreviewModel, PixelInspector.Source> inspectable = new ConcurrentHashMap<>();
    private final Map<PreviewModel, RenderResult> results = new ConcurrentHashMap<>();

    /** A render into {@code target} began: what the one before left is gone. */
    void forget(PreviewModel target) {
        inspectable.remove(target);
        results.remove(target);
    }

    void putResult(PreviewModel target, RenderResult result) {
        results.put(target, result);
    }

    void putInspectable(PreviewModel target, PixelInspector.Source source) {
        inspectable.put(target, source);
    }

    /** The result of the last render into {@code target} that ran to its end, or null. */
    RenderResult result(PreviewModel target) {
        return results.get(target);
    }

    /** What the last complete lass render into {@code target} left for the inspector, or null. */
    PixelInspector.Source inspectable(PreviewModel target) {
        return inspectable.get(target);
    }
}
