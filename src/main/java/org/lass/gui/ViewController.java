package org.lass.gui;

import static org.lass.gui.SwingSupport.bind;
import static org.lass.gui.SwingSupport.onEdt;
import static org.lass.gui.SwingSupport.onEdtGet;

import java.awt.Dimension;
import java.awt.Font;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;

import javax.swing.DefaultComboBoxModel;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JTextArea;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;

/**
 * The preview window's view controller: the image area ({@link ImagePanel}) with its zoom, pan and
 * keys, the view selector (image, samples, levels, error; for one render or both of a comparison),
 * and the pixel inspector a click starts ({@link PixelInspection}) with its report. It owns the image
 * area, the view selector and the report's text area; the window lays them out. Methods may be called from any thread.
 */
final class ViewController {
    private final PreviewModel model;
    private final PreviewModel modelB;
    private final CompareModel compare;
    private final BooleanSupplier comparing;
    private final Runnable refresh;
    private final PixelInspection inspection;
    private final ImagePanel imagePanel;
    private final JComboBox<PreviewViews.ViewKind> viewBox = new JComboBox<>();
    private final JTextArea inspectorArea = new JTextArea(6, 60);
    private boolean updatingViews;

    /**
     * Swing thread only.
     *
     * @param comparing whether the comparison is shown (else {@code model})
     * @param renderer the window's own renderer (inspections run there), or null when attached
     * @param showInspectorTab brings the inspector's tab to the front
     * @param refresh redraws the window
     */
    ViewController(PreviewModel model, PreviewModel modelB, CompareModel compare, BooleanSupplier comparing,
            PreviewRenderer renderer, Runnable showInspectorTab, Runnable refresh) {
        this.model = model;
        this.modelB = modelB;
        this.compare = compare;
        this.comparing = comparing;
        this.refresh = refresh;
        this.inspection = new PixelInspection(renderer, text -> SwingUtilities.invokeLater(() -> {
            inspectorArea.setText(text);
            inspectorArea.setCaretPosition(0);
            showInspectorTab.run();
        }));
        imagePanel = new ImagePanel(picture());
        imagePanel.onClick(this::pixelClicked);
        imagePanel.onZoom(refresh);
        viewBox.setMaximumSize(new Dimension(200, 30));
        viewBox.addActionListener(e -> viewChosen());
        inspectorArea.setEditable(false);
        inspectorArea.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 11));
        inspectorArea.setText("Click a pixel of a finished lass render to see its nodes.");
    }

    ImagePanel imagePanel() {
        return imagePanel;
    }

    JComboBox<PreviewViews.ViewKind> viewBox() {
        return viewBox;
    }

    /** The inspector's report of the last pixel clicked. */
    JTextArea inspectorArea() {
        return inspectorArea;
    }

    /** What the image area draws: the comparison, or the main render's view with its buckets in progress. */
    private ImagePanel.Picture picture() {
        return new ImagePanel.Picture() {
            @Override
            public BufferedImage image() {
                return comparing.getAsBoolean() ? compare.image() : model.views().image();
            }

            @Override
            public List<int[]> marks() {
                if (comparing.getAsBoolean() || model.views().current() != PreviewViews.ViewKind.IMAGE) {
                    return List.of();
                }
                return model.progress().bucketsInProgress();
            }
        };
    }

    /**
     * The keys of the image area (when it has the focus: {@code + - f 0 1} and the arrows) and of
     * the window ({@code root}: Ctrl+= / Ctrl+- / Ctrl+0 / Ctrl+1). Swing thread.
     */
    void bindKeys(JComponent root) {
        int focused = JComponent.WHEN_FOCUSED;
        bind(imagePanel, focused, "zoom-in", () -> zoomStep(1), KeyStroke.getKeyStroke('+'),
                KeyStroke.getKeyStroke('='), KeyStroke.getKeyStroke(KeyEvent.VK_ADD, 0));
        bind(imagePanel, focused, "zoom-out", () -> zoomStep(-1), KeyStroke.getKeyStroke('-'),
                KeyStroke.getKeyStroke(KeyEvent.VK_SUBTRACT, 0));
        bind(imagePanel, focused, "fit", this::zoomFit, KeyStroke.getKeyStroke('f'), KeyStroke.getKeyStroke('0'));
        bind(imagePanel, focused, "actual", this::zoomActual, KeyStroke.getKeyStroke('1'));
        bind(imagePanel, focused, "left", () -> pan(40, 0), KeyStroke.getKeyStroke(KeyEvent.VK_LEFT, 0));
        bind(imagePanel, focused, "right", () -> pan(-40, 0), KeyStroke.getKeyStroke(KeyEvent.VK_RIGHT, 0));
        bind(imagePanel, focused, "up", () -> pan(0, 40), KeyStroke.getKeyStroke(KeyEvent.VK_UP, 0));
        bind(imagePanel, focused, "down", () -> pan(0, -40), KeyStroke.getKeyStroke(KeyEvent.VK_DOWN, 0));
        int window = JComponent.WHEN_IN_FOCUSED_WINDOW;
        int ctrl = InputEvent.CTRL_DOWN_MASK;
        bind(root, window, "g-zoom-in", () -> zoomStep(1), KeyStroke.getKeyStroke(KeyEvent.VK_EQUALS, ctrl),
                KeyStroke.getKeyStroke(KeyEvent.VK_PLUS, ctrl));
        bind(root, window, "g-zoom-out", () -> zoomStep(-1), KeyStroke.getKeyStroke(KeyEvent.VK_MINUS, ctrl));
        bind(root, window, "g-fit", this::zoomFit, KeyStroke.getKeyStroke(KeyEvent.VK_0, ctrl));
        bind(root, window, "g-actual", this::zoomActual, KeyStroke.getKeyStroke(KeyEvent.VK_1, ctrl));
    }

    // ---- zoom and pan ---------------------------------------------------------------------

    /** Fits the image into the image area (as Fit does). */
    void zoomFit() {
        onEdt(() -> {
            imagePanel.zoom().fit();
            refresh.run();
        });
    }

    /** One image pixel per screen pixel (as 1:1 does). */
    void zoomActual() {
        onEdt(() -> {
            imagePanel.syncZoom();
            imagePanel.zoom().actualSize();
            refresh.run();
        });
    }

    /** Zooms in ({@code steps > 0}) or out about the image area's centre. */
    void zoomStep(double steps) {
        onEdt(() -> {
            ZoomState z = imagePanel.zoom();
            imagePanel.syncZoom();
            z.zoom(steps, z.viewWidth() / 2.0, z.viewHeight() / 2.0);
            refresh.run();
        });
    }

    private void pan(double dx, double dy) {
        imagePanel.zoom().pan(dx, dy);
        refresh.run();
    }

    /** A copy of the zoom as painted now. */
    ZoomState zoomState() {
        return onEdtGet(() -> {
            refresh.run();
            imagePanel.syncZoom();
            ZoomState z = imagePanel.zoom();
            ZoomState c = new ZoomState();
            c.viewport(z.viewWidth(), z.viewHeight());
            BufferedImage image = picture().image();
            if (image != null) {
                c.image(image.getWidth(), image.getHeight());
            }
            if (!z.isFit()) {
                c.zoomTo(z.scale(), 0, 0);
                c.pan(z.offsetX() - c.offsetX(), z.offsetY() - c.offsetY());
            }
            return c;
        });
    }

    /** The picture the image area shows now (view or comparison), unscaled. */
    BufferedImage shownPicture() {
        return onEdtGet(() -> picture().image());
    }

    /** The image area's rectangle on screen (the whole viewport of the zoom). */
    Rectangle imageAreaOnScreen() {
        return onEdtGet(() -> {
            refresh.run();
            Point origin = imagePanel.getLocationOnScreen();
            return new Rectangle(origin.x, origin.y, imagePanel.getWidth(), imagePanel.getHeight());
        });
    }

    /** The screen rectangle where the picture is drawn (the part of the image area it covers). */
    Rectangle viewAreaOnScreen() {
        return onEdtGet(() -> {
            refresh.run();
            imagePanel.syncZoom();
            Rectangle r = imagePanel.zoom().imageOnScreen();
            Point origin = imagePanel.getLocationOnScreen();
            return new Rectangle(origin.x + r.x, origin.y + r.y, r.width, r.height);
        });
    }

    // ---- views ----------------------------------------------------------------------------

    /** Switches the view (as the view selector does). */
    void setView(PreviewViews.ViewKind view) {
        onEdt(() -> {
            if (comparing.getAsBoolean()) {
                compare.setView(view);
            } else {
                model.views().show(view);
            }
            refresh.run();
        });
    }

    /** Offers the views that have data (of both renders when comparing) and repaints. Swing thread. */
    void refreshView() {
        List<PreviewViews.ViewKind> views = new ArrayList<>(model.views().available());
        if (comparing.getAsBoolean()) {
            views.retainAll(modelB.views().available());
        }
        DefaultComboBoxModel<PreviewViews.ViewKind> choices = (DefaultComboBoxModel<PreviewViews.ViewKind>) viewBox.getModel();
        boolean same = choices.getSize() == views.size();
        for (int i = 0; same && i < views.size(); i++) {
            same = choices.getElementAt(i) == views.get(i);
        }
        updatingViews = true;
        try {
            if (!same) {
                choices.removeAllElements();
                for (PreviewViews.ViewKind v : views) {
                    choices.addElement(v);
                }
            }
            choices.setSelectedItem(model.views().current());
        } finally {
            updatingViews = false;
        }
        imagePanel.repaint();
    }

    private void viewChosen() {
        if (updatingViews) {
            return;
        }
        PreviewViews.ViewKind chosen = (PreviewViews.ViewKind) viewBox.getSelectedItem();
        if (chosen != null && chosen != model.views().current()) {
            try {
                if (comparing.getAsBoolean()) {
                    compare.setView(chosen);
                } else {
                    model.views().show(chosen);
                }
            } catch (IllegalArgumentException e) {
                model.setMessage(e.getMessage());
            }
            refresh.run();
        }
    }

    // ---- inspector ------------------------------------------------------------------------

    private void pixelClicked(int x, int y) {
        PixelInspection.Pick pick = PixelInspection.pick(x, y, comparing.getAsBoolean(), compare, model, modelB);
        inspection.inspect(pick.target(), pick.x(), pick.y());
    }

    /**
     * Inspects pixel (x, y) of {@code target}'s last render (as a click does) and waits for the
     * report; null when that render cannot be inspected (none yet, not finished, Sunflow's ipr).
     */
    PixelInspector.PixelReport inspectAndWait(PreviewModel target, int x, int y) throws InterruptedException {
        CompletableFuture<PixelInspector.PixelReport> done = inspection.inspect(target, x, y);
        try {
            return done.get(60, TimeUnit.SECONDS);
        } catch (java.util.concurrent.ExecutionException | java.util.concurrent.TimeoutException e) {
            throw new IllegalStateException("the inspector failed: " + e, e);
        }
    }
}
