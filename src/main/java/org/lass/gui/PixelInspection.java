package org.lass.gui;

import java.util.concurrent.CompletableFuture;
import java.util.function.Consumer;

/**
 * The preview window's pixel inspector controller: which render and pixel a click on the image
 * area means (in a comparison, the side it falls on), the inspection on the renderer's thread, and
 * the text it shows. The view controller hands in how to show a text in the inspector tab.
 */
final class PixelInspection {
    /** A pixel of one render. */
    record Pick(PreviewModel target, int x, int y) {
    }

    private final PreviewRenderer renderer;
    private final Consumer<String> show;

    /**
     * @param renderer the window's own renderer, or null for an attached window (nothing to inspect)
     * @param show shows a text in the inspector tab; called from any thread
     */
    PixelInspection(PreviewRenderer renderer, Consumer<String> show) {
        this.renderer = renderer;
        this.show = show;
    }

    /** The render and pixel that a click at image-area pixel ({@code x}, {@code y}) means. */
    static Pick pick(int x, int y, boolean comparing, CompareModel compare, PreviewModel a, PreviewModel b) {
        PreviewModel target = a;
        int px = x;
        if (comparing) {
            CompareModel.Mode mode = compare.mode();
            int width = a.width();
            if (mode == CompareModel.Mode.B) {
                target = b;
            } else if (mode == CompareModel.Mode.SIDE_BY_SIDE && x >= width + CompareModel.GAP) {
                target = b;
                px = x - width - CompareModel.GAP;
            } else if (mode == CompareModel.Mode.WIPE && x >= CompareModel.wipeColumn(compare.wipe(), width)) {
                target = b;
            }
        }
        return new Pick(target, px, y);
    }

    /** Inspects pixel ({@code x}, {@code y}) of {@code target}'s last render; the report, or null when it cannot be inspected. */
    CompletableFuture<PixelInspector.PixelReport> inspect(PreviewModel target, int x, int y) {
        CompletableFuture<PixelInspector.PixelReport> done = new CompletableFuture<>();
        if (renderer == null || x >= target.width() || y >= target.height()) {
            done.complete(null);
            return done;
        }
        PixelInspector.Source source = renderer.inspectable(target);
        if (source == null) {
            show.accept("Pixel (" + x + ", " + y + "): only a finished render with lass's sampler can be inspected.");
            done.complete(null);
            return done;
        }
        show.accept("Inspecting pixel (" + x + ", " + y + ") ...");
        int renderSamples = target.progress().samplesAt(x, y);
        renderer.submit(() -> {
            try {
                PixelInspector.PixelReport report = PixelInspector.inspect(source, x, y);
                show.accept(report.text(renderSamples));
                done.complete(report);
            } catch (RuntimeException | LinkageError e) {
                show.accept("The inspector failed: " + PreviewRenderer.oneLine(e));
                done.complete(null);
            }
        });
        return done;
    }
}
