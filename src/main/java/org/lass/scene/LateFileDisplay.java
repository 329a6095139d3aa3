package org.lass.scene;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;

import org.lass.io.AtomicFile;
import org.sunflow.PluginRegistry;
import org.sunflow.core.Display;
import org.sunflow.image.BitmapWriter;
import org.sunflow.image.Color;

/**
 * Sunflow's {@code FileDisplay}, except that the file appears only when the image is complete: the
 * temporary file of an {@link AtomicFile} is created in {@link #imageEnd()}, written, and left for
 * {@link ImageFile#commit()} to move into place. A render killed before its end leaves no file.
 *
 * <p>Sunflow's PNG, TGA, HDR and IGI writers keep the image in memory and open their file only in
 * {@code closeFile}, so tiles go to them as they arrive (no extra memory). Any other writer (EXR
 * opens its file in {@code writeHeader} and writes tiles as they come) gets the tiles replayed in
 * their order of arrival at the end, from a copy held here.
 */
final class LateFileDisplay implements Display {
    /** Writers whose {@code openFile}, {@code writeHeader} and {@code writeTile} touch no file. */
    private static final Set<String> WRITE_AT_CLOSE = Set.of("png", "tga", "hdr", "igi");

    private record Tile(int x, int y, int w, int h, Color[] colours, float[] alpha) {
    }

    private final AtomicFile file;
    private final BitmapWriter writer;
    private final boolean atClose;
    private final List<Tile> tiles = new ArrayList<>();
    private int width;
    private int height;
    private int bucketSize;
    private IOException failure;

    LateFileDisplay(AtomicFile file, String extension) {
        this.file = file;
        this.writer = PluginRegistry.bitmapWriterPlugins.createObject(extension);
        this.atClose = WRITE_AT_CLOSE.contains(extension);
        if (writer == null) {
            throw new RenderOptionException("unknown output image format \"" + extension + "\"");
        }
    }

    @Override
    public synchronized void imageBegin(int w, int h, int bucket) {
        width = w;
        height = h;
        bucketSize = bucket;
        tiles.clear();
        failure = null;
        if (atClose) {
            try {
                writer.openFile(file.temp().toString());
                writer.writeHeader(w, h, bucket);
            } catch (IOException | RuntimeException e) {
                failure = e instanceof IOException io ? io : new IOException(e.getMessage(), e);
            }
        }
    }

    @Override
    public void imagePrepare(int x, int y, int w, int h, int id) {
    }

    @Override
    public synchronized void imageUpdate(int x, int y, int w, int h, Color[] data, float[] alpha) {
        if (failure != null) {
            return;
        }
        if (!atClose) {
            Color[] copy = new Color[w * h];
            for (int i = 0; i < copy.length; i++) {
                copy[i] = data[i] == null ? null : data[i].copy();
            }
            tiles.add(new Tile(x, y, w, h, copy, alpha.clone()));
            return;
        }
        try {
            writer.writeTile(x, y, w, h, data, alpha);
        } catch (IOException | RuntimeException e) {
            failure = e instanceof IOException io ? io : new IOException(e.getMessage(), e);
        }
    }

    @Override
    public void imageFill(int x, int y, int w, int h, Color c, float alpha) {
        Color[] colours = new Color[w * h];
        float[] alphas = new float[w * h];
        for (int i = 0; i < colours.length; i++) {
            colours[i] = c;
            alphas[i] = alpha;
        }
        imageUpdate(x, y, w, h, colours, alphas);
    }

    @Override
    public synchronized void imageEnd() {
        if (failure != null) {
            return;
        }
        try {
            file.create();
            if (!atClose) {
                writer.openFile(file.temp().toString());
                writer.writeHeader(width, height, bucketSize);
                for (Tile t : tiles) {
                    writer.writeTile(t.x(), t.y(), t.w(), t.h(), t.colours(), t.alpha());
                }
                tiles.clear();
            }
            writer.closeFile();
        } catch (IOException | RuntimeException e) {
            failure = e instanceof IOException io ? io : new IOException(e.getMessage(), e);
        }
    }

    /** Why the image could not be written, or null. */
    synchronized IOException failure() {
        return failure;
    }
}
