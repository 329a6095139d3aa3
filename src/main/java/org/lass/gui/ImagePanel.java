package org.lass.gui;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.AffineTransform;
import java.awt.image.BufferedImage;

import javax.swing.JComponent;

/**
 * Draws the model's current view at 1:1 in device pixels from the top-left corner, without
 * interpolation, and in the image view the outlines of buckets in progress (corner marks, as
 * Sunflow's own window draws them).
 */
final class ImagePanel extends JComponent {
    private static final long serialVersionUID = 1L;
    private static final int CORNER = 4;
    private static final Color BACKGROUND = new Color(0x303030);
    private static final Color BUCKET = new Color(0xd0d0d0);

    private final transient PreviewModel model;

    ImagePanel(PreviewModel model) {
        this.model = model;
        setOpaque(true);
    }

    /** The view's size, so a scroll pane shows all of it. */
    @Override
    public Dimension getPreferredSize() {
        BufferedImage image = model.viewImage();
        if (image == null) {
            return new Dimension(320, 240);
        }
        double scale = deviceScale();
        return new Dimension((int) Math.ceil(image.getWidth() / scale), (int) Math.ceil(image.getHeight() / scale));
    }

    private double deviceScale() {
        return getGraphicsConfiguration() == null ? 1
                : getGraphicsConfiguration().getDefaultTransform().getScaleX();
    }

    @Override
    protected void paintComponent(Graphics graphics) {
        Graphics2D g = (Graphics2D) graphics.create();
        try {
            g.setColor(BACKGROUND);
            g.fillRect(0, 0, getWidth(), getHeight());
            BufferedImage image = model.viewImage();
            if (image == null) {
                return;
            }
            // Undo any HiDPI scale so that one image pixel is one screen pixel.
            AffineTransform t = g.getTransform();
            g.setTransform(new AffineTransform(1, 0, 0, 1, t.getTranslateX(), t.getTranslateY()));
            g.setRenderingHint(RenderingHints.KEY_INTERPOLATION, RenderingHints.VALUE_INTERPOLATION_NEAREST_NEIGHBOR);
            g.drawImage(image, 0, 0, null);
            if (model.view() == PreviewModel.View.IMAGE) {
                g.setColor(BUCKET);
                g.setStroke(new BasicStroke(1));
                for (int[] b : model.bucketsInProgress()) {
                    drawCorners(g, b[0], b[1], b[2], b[3]);
                }
            }
        } finally {
            g.dispose();
        }
    }

    private static void drawCorners(Graphics2D g, int x, int y, int w, int h) {
        int x1 = x + w - 1;
        int y1 = y + h - 1;
        int c = Math.min(CORNER, Math.max(1, Math.min(w, h) / 2));
        g.drawLine(x, y, x + c, y);
        g.drawLine(x, y, x, y + c);
        g.drawLine(x1, y, x1 - c, y);
        g.drawLine(x1, y, x1, y + c);
        g.drawLine(x, y1, x + c, y1);
        g.drawLine(x, y1, x, y1 - c);
        g.drawLine(x1, y1, x1 - c, y1);
        g.drawLine(x1, y1, x1, y1 - c);
    }
}
