package org.lass.gui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;

import javax.swing.BorderFactory;
import javax.swing.DefaultComboBoxModel;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JFileChooser;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JToolBar;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import javax.swing.WindowConstants;
import javax.swing.filechooser.FileNameExtensionFilter;

import org.lass.metrics.ImageBuffer;
import org.lass.metrics.ImageIo;
import org.lass.sampling.RenderSession;
import org.lass.scene.RenderStats;
import org.sunflow.core.Display;
import org.sunflow.system.UI;

/**
 * The preview window: the image area (buckets appear as they finish; heatmap views of samples,
 * refine levels and error), a view selector, Open scene / Render / Cancel / Save image buttons
 * and a status line. It only draws a {@link PreviewModel}; renders run in a
 * {@link PreviewRenderer} (own renders) or in the caller ({@link #attach}).
 *
 * <p>Closing the window cancels the render and, for own renders, waits for its thread to end
 * before the window goes away, so no thread is left behind. Every method may be called from
 * any thread.
 */
public final class PreviewWindow {
    private static final int REFRESH_MILLIS = 100;

    private final PreviewModel model;
    private final PreviewRenderer renderer;
    private final Display display;
    private final RenderSession attachedSession;
    private final CountDownLatch closed = new CountDownLatch(1);
    private final AtomicBoolean closing = new AtomicBoolean();
    private volatile PreviewRequest request;

    private JFrame frame;
    private ImagePanel imagePanel;
    private JScrollPane scroll;
    private JLabel status;
    private JLabel legend;
    private JComboBox<PreviewModel.View> viewBox;
    private JButton openButton;
    private JButton renderButton;
    private JButton cancelButton;
    private JButton saveButton;
    private Timer refreshTimer;
    private long shownVersion = -1;
    private Dimension shownSize;
    private boolean updatingViews;

    private PreviewWindow(PreviewModel model, PreviewRenderer renderer, Display display, RenderSession attachedSession,
            PreviewRequest request) {
        this.model = model;
        this.renderer = renderer;
        this.display = display;
        this.attachedSession = attachedSession;
        this.request = request;
    }

    // ---- opening --------------------------------------------------------------------------

    /**
     * Makes sure Swing can open a window: when Java was started headless (the lass launcher
     * does so) but a display is set and AWT has not started yet, headless mode is turned off.
     *
     * @throws IllegalStateException with a one-line reason when no window can be opened
     */
    public static void requireDisplay() {
        String display = System.getenv("DISPLAY");
        boolean hasDisplayVariable = display != null && !display.isBlank();
        boolean unix = !System.getProperty("os.name", "").toLowerCase(java.util.Locale.ROOT).startsWith("windows")
                && !System.getProperty("os.name", "").toLowerCase(java.util.Locale.ROOT).startsWith("mac");
        if ("true".equals(System.getProperty("java.awt.headless")) && (hasDisplayVariable || !unix)) {
            System.setProperty("java.awt.headless", "false");
        }
        if (unix && !hasDisplayVariable) {
            throw new IllegalStateException("the preview window needs a display, and DISPLAY is not set"
                    + " (run under X, or Xvfb for a virtual one)");
        }
        if (GraphicsEnvironment.isHeadless()) {
            throw new IllegalStateException("the preview window needs a display, and Java is running headless"
                    + " (-Djava.awt.headless=true)");
        }
    }

    /**
     * Opens a window with its own renderer. With {@code request}, rendering starts at once;
     * without one, the user opens a scene, rendered with the policy and overrides of
     * {@code template} (or the defaults when it is null too).
     *
     * @param request the first render (scene, policy, overrides), or null to wait for Open scene
     * @param template settings for scenes opened later (policy, overrides); used when request is null
     * @param reference the image to compare against, or null
     * @param referenceName how to name the reference in the window
     */
    public static PreviewWindow open(PreviewRequest request, PreviewRequest template, ImageBuffer reference,
            String referenceName) {
        requireDisplay();
        PreviewModel model = new PreviewModel();
        model.setReference(reference, referenceName);
        PreviewRenderer renderer = new PreviewRenderer(model);
        PreviewWindow window = new PreviewWindow(model, renderer, model, null, request != null ? request : template);
        window.build("lass preview");
        if (request != null) {
            renderer.start(request);
        } else {
            model.setMessage("open a scene to render");
        }
        return window;
    }

    /**
     * Opens a window that shows a render driven by the caller, e.g. {@code lass render ...
     * --preview}: pass {@link #display()} to the render (alone, or as the forward of a
     * {@code CapturingDisplay}), then call {@link #renderFinished} or {@link #renderFailed}, and
     * {@link #awaitClosed()} to keep the window up until the user closes it. Open scene and
     * Render are disabled; Cancel and closing the window cancel {@code session} (or, without a
     * session, Sunflow's current task through {@code UI.taskCancel()}).
     *
     * @param title the window title (e.g. the scene file)
     * @param session the lass session of the render, for the samples and level views; may be null
     * @param reference the image to compare against, or null
     * @param referenceName how to name the reference
     * @throws IllegalStateException when there is no display
     */
    public static PreviewWindow attach(String title, RenderSession session, ImageBuffer reference,
            String referenceName) {
        requireDisplay();
        PreviewModel model = new PreviewModel();
        model.setReference(reference, referenceName);
        model.setTitle(title);
        model.setCancelAction(session != null ? session::cancel : UI::taskCancel);
        model.renderStarted();
        PreviewWindow window = new PreviewWindow(model, null, new SessionDisplay(model, session), session, null);
        window.build("lass render - " + title);
        return window;
    }

    private void build(String initialTitle) {
        onEdt(() -> {
            frame = new JFrame(initialTitle);
            frame.setDefaultCloseOperation(WindowConstants.DO_NOTHING_ON_CLOSE);
            frame.addWindowListener(new WindowAdapter() {
                @Override
                public void windowClosing(WindowEvent e) {
                    close();
                }
            });

            JToolBar toolbar = new JToolBar();
            toolbar.setFloatable(false);
            openButton = new JButton("Open scene...");
            renderButton = new JButton("Render");
            cancelButton = new JButton("Cancel");
            saveButton = new JButton("Save image...");
            openButton.addActionListener(e -> chooseScene());
            renderButton.addActionListener(e -> rerender());
            cancelButton.addActionListener(e -> model.requestCancel());
            saveButton.addActionListener(e -> chooseSaveTarget());
            viewBox = new JComboBox<>();
            viewBox.setMaximumSize(new Dimension(220, 30));
            viewBox.addActionListener(e -> viewChosen());
            toolbar.add(openButton);
            toolbar.add(renderButton);
            toolbar.add(cancelButton);
            toolbar.add(saveButton);
            toolbar.addSeparator();
            toolbar.add(new JLabel("View: "));
            toolbar.add(viewBox);

            imagePanel = new ImagePanel(model);
            scroll = new JScrollPane(imagePanel);
            scroll.setBorder(BorderFactory.createEmptyBorder());

            legend = new JLabel(" ");
            status = new JLabel(" ");
            legend.setBorder(BorderFactory.createEmptyBorder(2, 6, 2, 6));
            status.setBorder(BorderFactory.createEmptyBorder(2, 6, 4, 6));
            JPanel south = new JPanel(new BorderLayout());
            south.add(legend, BorderLayout.NORTH);
            south.add(status, BorderLayout.SOUTH);

            frame.getContentPane().add(toolbar, BorderLayout.NORTH);
            frame.getContentPane().add(scroll, BorderLayout.CENTER);
            frame.getContentPane().add(south, BorderLayout.SOUTH);
            refresh(true);
            frame.setSize(760, 560);
            frame.setLocation(0, 0);
            frame.setVisible(true);

            refreshTimer = new Timer(REFRESH_MILLIS, e -> refresh(false));
            refreshTimer.start();
        });
    }

    // ---- what callers use -----------------------------------------------------------------

    /** The model the window draws. */
    public PreviewModel model() {
        return model;
    }

    /** The display a caller-driven render writes into ({@link #attach}). */
    public Display display() {
        return display;
    }

    /** The caller-driven render returned; {@code stats} may be null when unknown. */
    public void renderFinished(RenderStats stats) {
        if (display instanceof SessionDisplay sessionDisplay) {
            sessionDisplay.bindFinal();
        }
        RenderSession s = attachedSession;
        Double spp = s != null && s.settings() != null ? s.primarySamplesPerPixel()
                : stats != null ? stats.primarySamplesPerPixel() : null;
        model.renderFinished(new PreviewModel.Cost(spp, stats == null ? null : stats.totalRays(),
                s == null ? null : s.counters()));
    }

    /** The caller-driven render failed with this reason. */
    public void renderFailed(String reason) {
        model.renderFailed(reason);
    }

    /** Starts a render of {@code next} (cancelling and waiting for the one running); own renders only. */
    public void render(PreviewRequest next) {
        if (renderer == null) {
            throw new IllegalStateException("this window shows a render driven elsewhere");
        }
        request = Objects.requireNonNull(next, "request");
        renderer.start(next);
    }

    /** Waits until the current own render ended (at most {@code millis}, 0 forever); true when it did. */
    public boolean awaitRender(long millis) throws InterruptedException {
        return renderer == null || renderer.awaitIdle(millis);
    }

    /** Switches the view (as the view selector does). */
    public void setView(PreviewModel.View view) {
        onEdt(() -> {
            model.setView(view);
            refresh(true);
        });
    }

    /** Writes the image (8-bit PNG with alpha) atomically. */
    public void saveImage(Path target) throws IOException {
        BufferedImage image = model.imageForSaving();
        if (image == null) {
            throw new IOException("nothing rendered yet, no image to save");
        }
        ImageIo.writePng(image, target);
    }

    /** The screen rectangle of the image area's top-left part that shows the current view at 1:1. */
    public Rectangle viewAreaOnScreen() {
        AtomicReference<Rectangle> area = new AtomicReference<>();
        onEdt(() -> {
            refresh(true);
            BufferedImage image = model.viewImage();
            Point origin = imagePanel.getLocationOnScreen();
            int w = image == null ? 0 : Math.min(image.getWidth(), imagePanel.getWidth());
            int h = image == null ? 0 : Math.min(image.getHeight(), imagePanel.getHeight());
            area.set(new Rectangle(origin.x, origin.y, w, h));
        });
        return area.get();
    }

    /** The window's rectangle on screen. */
    public Rectangle windowOnScreen() {
        AtomicReference<Rectangle> area = new AtomicReference<>();
        onEdt(() -> {
            refresh(true);
            area.set(new Rectangle(frame.getLocationOnScreen(), frame.getSize()));
        });
        return area.get();
    }

    /** Resizes the window so that the whole view and the status line fit. */
    public void fitToView() {
        onEdt(() -> {
            refresh(true);
            frame.pack();
        });
    }

    /**
     * Cancels the render and closes the window; own render threads are waited for first. Returns
     * at once; {@link #awaitClosed()} waits for the window to be gone.
     */
    public void close() {
        if (!closing.compareAndSet(false, true)) {
            return;
        }
        model.requestCancel();
        Thread closer = new Thread(() -> {
            try {
                if (renderer != null) {
                    renderer.shutdown();
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            } finally {
                SwingUtilities.invokeLater(() -> {
                    if (refreshTimer != null) {
                        refreshTimer.stop();
                    }
                    if (frame != null) {
                        frame.dispose();
                    }
                    closed.countDown();
                });
            }
        }, "lass-preview-close");
        closer.start();
    }

    /** Waits until the window is closed (by the user or {@link #close()}). */
    public void awaitClosed() throws InterruptedException {
        closed.await();
    }

    /** Waits at most {@code millis} for the window to close; true when it did. */
    public boolean awaitClosed(long millis) throws InterruptedException {
        return closed.await(millis, TimeUnit.MILLISECONDS);
    }

    // ---- Swing side -----------------------------------------------------------------------

    private void refresh(boolean force) {
        long version = model.version();
        if (!force && version == shownVersion) {
            return;
        }
        shownVersion = version;
        String title = model.title();
        if (!title.isEmpty()) {
            frame.setTitle((renderer == null ? "lass render - " : "lass preview - ") + title);
        }
        status.setText(model.statusText());
        legend.setText(html(model.legendText()));
        updateViewChoices();
        boolean busy = model.state().busy();
        openButton.setEnabled(renderer != null);
        renderButton.setEnabled(renderer != null && request != null && request.scene() != null);
        cancelButton.setEnabled(busy);
        saveButton.setEnabled(model.hasImage());
        Dimension size = imagePanel.getPreferredSize();
        if (!size.equals(shownSize)) {
            shownSize = size;
            imagePanel.revalidate();
        }
        imagePanel.repaint();
    }

    private static String html(String text) {
        String escaped = text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
        return "<html><body style='width: 560px'>" + escaped + "</body></html>";
    }

    private void updateViewChoices() {
        List<PreviewModel.View> views = model.availableViews();
        DefaultComboBoxModel<PreviewModel.View> choices = (DefaultComboBoxModel<PreviewModel.View>) viewBox.getModel();
        boolean same = choices.getSize() == views.size();
        for (int i = 0; same && i < views.size(); i++) {
            same = choices.getElementAt(i) == views.get(i);
        }
        updatingViews = true;
        try {
            if (!same) {
                choices.removeAllElements();
                for (PreviewModel.View v : views) {
                    choices.addElement(v);
                }
            }
            choices.setSelectedItem(model.view());
        } finally {
            updatingViews = false;
        }
    }

    private void viewChosen() {
        if (updatingViews) {
            return;
        }
        PreviewModel.View chosen = (PreviewModel.View) viewBox.getSelectedItem();
        if (chosen != null && chosen != model.view()) {
            try {
                model.setView(chosen);
            } catch (IllegalArgumentException e) {
                model.setMessage(e.getMessage());
            }
            refresh(true);
        }
    }

    private void chooseScene() {
        JFileChooser chooser = new JFileChooser(request != null && request.scene() != null
                ? request.scene().toAbsolutePath().getParent().toFile() : new java.io.File("."));
        chooser.setFileFilter(new FileNameExtensionFilter("Sunflow scenes (.sc, .sca, .scb, .java)",
                "sc", "sca", "scb", "java"));
        if (chooser.showOpenDialog(frame) == JFileChooser.APPROVE_OPTION) {
            Path scene = chooser.getSelectedFile().toPath();
            PreviewRequest base = request != null ? request
                    : new PreviewRequest(scene, PolicyChoice.defaults(), null, null, null);
            render(base.withScene(scene));
        }
    }

    private void rerender() {
        if (request != null && request.scene() != null) {
            render(request);
        }
    }

    private void chooseSaveTarget() {
        JFileChooser chooser = new JFileChooser();
        chooser.setFileFilter(new FileNameExtensionFilter("PNG images", "png"));
        if (chooser.showSaveDialog(frame) != JFileChooser.APPROVE_OPTION) {
            return;
        }
        Path target = chooser.getSelectedFile().toPath();
        if (!target.getFileName().toString().toLowerCase(java.util.Locale.ROOT).endsWith(".png")) {
            target = target.resolveSibling(target.getFileName() + ".png");
        }
        try {
            saveImage(target);
            model.setMessage("saved " + target);
        } catch (IOException e) {
            model.setMessage("error: " + e.getMessage());
        }
    }

    private static void onEdt(Runnable action) {
        if (SwingUtilities.isEventDispatchThread()) {
            action.run();
            return;
        }
        try {
            SwingUtilities.invokeAndWait(action);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while waiting for the window", e);
        } catch (InvocationTargetException e) {
            Throwable cause = e.getCause();
            if (cause instanceof RuntimeException runtime) {
                throw runtime;
            }
            throw new IllegalStateException("the window failed: " + cause, cause);
        }
    }
}
