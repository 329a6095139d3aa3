package org.lass.gui;

import static org.lass.gui.SwingSupport.button;

import java.awt.Component;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Locale;

import javax.swing.JButton;
import javax.swing.JFileChooser;
import javax.swing.filechooser.FileNameExtensionFilter;

import org.lass.image.ImageBuffer;
import org.lass.image.ImageIo;

/**
 * The preview's image files and its reference: Reference... (a PNG read as the reference of both
 * renders: PSNR in the status line, the error view), the reference a full render makes, and Save
 * image... (the main render written as a PNG). It owns the Save image button; the window lays it out.
 */
final class ImageFiles {
    private final PreviewModel model;
    private final CompareModel compare;
    private final ConsoleModel console;
    private final Component parent;
    private final JButton saveImageButton;

    /**
     * Swing thread only.
     *
     * @param model the main render (what Save image writes, where messages show)
     * @param compare holds the reference of both renders
     * @param parent the dialogs' parent
     */
    ImageFiles(PreviewModel model, CompareModel compare, ConsoleModel console, Component parent) {
        this.model = model;
        this.compare = compare;
        this.console = console;
        this.parent = parent;
        saveImageButton = button("Save image...", e -> chooseSaveTarget());
    }

    JButton saveImageButton() {
        return saveImageButton;
    }

    /** Enables Save image when there is an image. Swing thread. */
    void refreshControls() {
        saveImageButton.setEnabled(model.hasImage());
    }

    /** Reference...: a PNG chosen in a dialog. Swing thread. */
    void chooseReference() {
        JFileChooser chooser = new JFileChooser();
        chooser.setFileFilter(new FileNameExtensionFilter("PNG images", "png"));
        if (chooser.showOpenDialog(parent) != JFileChooser.APPROVE_OPTION) {
            return;
        }
        Path file = chooser.getSelectedFile().toPath();
        try {
            setReference(ImageIo.readBuffer(file), file.getFileName().toString());
        } catch (IOException | RuntimeException e) {
            model.setMessage("error: " + PreviewRenderer.oneLine(e));
        }
    }

    /** Sets the reference image of both renders (PSNR, error view). */
    void setReference(ImageBuffer reference, String name) {
        compare.setReference(reference, name);
        console.lass("reference " + name);
    }

    /** Save image...: a PNG target chosen in a dialog. Swing thread. */
    private void chooseSaveTarget() {
        JFileChooser chooser = new JFileChooser();
        chooser.setFileFilter(new FileNameExtensionFilter("PNG images", "png"));
        if (chooser.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION) {
            return;
        }
        Path target = chooser.getSelectedFile().toPath();
        if (!target.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".png")) {
            target = target.resolveSibling(target.getFileName() + ".png");
        }
        try {
            saveImage(target);
            model.setMessage("saved " + target);
        } catch (IOException e) {
            model.setMessage("error: " + e.getMessage());
        }
    }

    /** Writes the image (8-bit PNG with alpha) atomically. */
    private void saveImage(Path target) throws IOException {
        BufferedImage image = model.imageForSaving();
        if (image == null) {
            throw new IOException("nothing rendered yet, no image to save");
        }
        ImageIo.writePng(image, target);
    }
}
