package org.lass.gui;

import static org.lass.gui.SwingSupport.onEdt;
import static org.lass.gui.SwingSupport.onEdtGet;

import java.awt.BorderLayout;
import java.awt.GraphicsEnvironment;
import java.awt.Rectangle;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;

import javax.swing.JComponent;
import javax.swing.JFrame;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import javax.swing.WindowConstants;

import org.lass.image.ImageBuffer;
import org.lass.sampling.RenderSession;
import org.lass.scene.RenderStats;
import org.sunflow.core.Display;
import org.sunflow.system.UI;

/**
 * The preview window, in the manner of Sunflow's own: a scene editor (New, Open, Save, Save As,
 * Build), the image area (fit, zoom, 1:1, pan; views of the image, samples per pixel, refine
 * levels and error), Render / IPR / Cancel, a comparison of two policies, a console with
 * Sunflow's and lass's log, a pixel inspector, and a status line.
 *
 * <p>This class is the frame's life cycle: it opens the window (its widgets laid out by
 * {@link WindowLayout}), binds the editor's keys, refreshes what changed every 100 ms, and closes. The work is the controllers': {@link EditorController} (the
 * editor, files, Build), {@link RenderController} (renders, the comparison, the reference, the
 * status, through its {@link PolicyControls}, {@link CompareControls} and {@link ImageFiles}) and {@link ViewController} (zoom, pan, views, the inspector), drawing the models
 * ({@link PreviewModel}, {@link CompareModel}, {@link ConsoleModel}, {@link SceneDocument},
 * {@link ZoomState}). Renders run in a {@link PreviewRenderer} (own renders) or in the caller
 * ({@link #attach}). Programs drive the window through {@link #driver()}.
 *
 * <p>Closing the window cancels the render and, for own renders, waits for its thread to end
 * before the window goes away, so no thread is left behind. Public methods may be called from
 * any thread.
 */
public final class PreviewWindow {
    private static final int REFRESH_MILLIS = 100;

    private final PreviewModel model;
    private final PreviewRenderer renderer;
    /** False for a window attached to a render driven elsewhere: no editing, no own renders. */
    private final boolean editable;
    private final CountDownLatch closed = new CountDownLatch(1);
    private final AtomicBoolean closing = new AtomicBoolean();
    private final JFrame frame;
    private final RenderController render;
    private final EditorController editor;
    private final ViewController view;
    private final ConsolePane consolePane;
    private final WindowDriver driver;
    private final WindowLayout layout = new WindowLayout();
    private final Timer refreshTimer;
    private long shownVersion = -1;

    /** Builds the window and shows it; Swing thread only. {@code renderer} null: attached. */
    private PreviewWindow(PreviewModel model, PreviewModel modelB, PreviewRenderer renderer, Display display,
            RenderSession attachedSession, PreviewRequest request, String initialTitle) {
        this.model = model;
        this.renderer = renderer;
        this.editable = renderer != null;
        CompareModel compare = new CompareModel(model, modelB);
        ConsoleModel console = new ConsoleModel();
        if (renderer != null) {
            renderer.log(console::lass);
        }
        frame = new JFrame(initialTitle);
        render = new RenderController(model, modelB, compare, console, renderer, display, attachedSession, request,
                this::editorSource, frame, this::refreshNow);
        editor = new EditorController(editable, renderer, model, console, frame, render::sceneFileChanged,
                render::renderCurrent, this::refreshTitle, this::refreshNow);
        view = new ViewController(model, modelB, compare, render.shown()::comparing, renderer,
                layout::selectInspector, this::refreshNow);
        consolePane = new ConsolePane(console);
        driver = new WindowDriver(this, compare, console, editor, render, view);

        frame.setDefaultCloseOperation(WindowConstants.DO_NOTHING_ON_CLOSE);
        frame.addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosing(WindowEvent e) {
                if (editor.confirmDiscard("close the window")) {
                    close();
                }
            }
        });
        frame.getContentPane().add(layout.toolbars(editor, render, view), BorderLayout.NORTH);
        bindKeys();

        frame.getContentPane().add(layout.centre(editor, view, consolePane), BorderLayout.CENTER);
        frame.getContentPane().add(layout.south(), BorderLayout.SOUTH);

        consolePane.install();
        refresh(true);
        frame.setSize(1180, 800);
        frame.setLocation(0, 0);
        frame.setVisible(true);

        refreshTimer = new Timer(REFRESH_MILLIS, e -> refresh(false));
        refreshTimer.start();
    }

    // ---- opening --------------------------------------------------------------------------

    /**
     * Makes sure Swing can open a window: when Java was started headless (the lass launcher
     * does so) but a display is set and AWT has not started yet, headless mode is turned off.
     * (So this class holds no AWT object in a static field: loading one, e.g. a Color, starts
     * AWT and fixes headless mode before this runs.)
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
     * Opens a window with its own renderer. With {@code request}, the scene is loaded into the
     * editor and rendered at once; without one, the editor starts empty (write a scene, or Open
     * one) and renders use the policy and overrides of {@code template} (or the defaults).
     *
     * @param request the first render (scene, policy, overrides), or null for an empty editor
     * @param template settings for scenes opened later (policy, overrides); used when request is null
     * @param reference the image to compare against, or null
     * @param referenceName how to name the reference in the window
     */
    public static PreviewWindow open(PreviewRequest request, PreviewRequest template, ImageBuffer reference,
            String referenceName) {
        requireDisplay();
        PreviewModel model = new PreviewModel();
        model.setReference(reference, referenceName);
        PreviewModel modelB = new PreviewModel();
        modelB.setReference(reference, referenceName);
        PreviewRenderer renderer = new PreviewRenderer(model);
        PreviewRequest base = request != null ? request : template != null ? template
                : new PreviewRequest(null, PreviewChoice.defaults(), (int[]) null, null, null);
        PreviewWindow window = onEdtGet(() -> new PreviewWindow(model, modelB, renderer, model, null, base,
                "lass preview"));
        if (request != null && request.scene() != null) {
            window.editor.loadEditor(request.scene());
            window.render.renderCurrent();
        } else {
            model.setMessage("write a scene or open one, then Render");
        }
        return window;
    }

    /**
     * Opens a window that shows a render driven by the caller, e.g. {@code lass render ...
     * --preview}: pass {@link #display()} to the render (alone, or as the forward of a
     * {@code CapturingDisplay}), then call {@link #renderFinished} or {@link #renderFailed}, and
     * {@link #awaitClosed()} to keep the window up until the user closes it. The editor and the
     * render buttons are disabled; Cancel and closing the window cancel {@code session} (or,
     * without a session, Sunflow's current task through {@code UI.taskCancel()}).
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
        PreviewModel modelB = new PreviewModel();
        return onEdtGet(() -> new PreviewWindow(model, modelB, null, new SessionDisplay(model, session), session,
                null, "lass render - " + title));
    }

    // ---- what callers use -----------------------------------------------------------------

    /** What a program may do with the window, as a user would (the screenshot tool, the GUI tests). */
    public PreviewDriver driver() {
        return driver;
    }

    /** The display a caller-driven render writes into ({@link #attach}). */
    public Display display() {
        return render.display();
    }

    /** The caller-driven render returned; {@code stats} may be null when unknown. */
    public void renderFinished(RenderStats stats) {
        render.renderFinished(stats);
    }

    /** The caller-driven render failed with this reason. */
    public void renderFailed(String reason) {
        render.renderFailed(reason);
    }

    /**
     * Cancels the render and closes the window; own render threads are waited for first. Returns
     * at once; {@link #awaitClosed()} waits for the window to be gone.
     */
    public void close() {
        if (!closing.compareAndSet(false, true)) {
            return;
        }
        render.cancel();
        Thread closer = new Thread(() -> {
            try {
                if (renderer != null) {
                    renderer.shutdown();
                }
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
            } finally {
                SwingUtilities.invokeLater(() -> {
                    refreshTimer.stop();
                    consolePane.uninstall();
                    frame.dispose();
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
    boolean awaitClosed(long millis) throws InterruptedException {
        return closed.await(millis, TimeUnit.MILLISECONDS);
    }

    /** The window's rectangle on screen. */
    Rectangle onScreen() {
        return onEdtGet(() -> {
            refresh(true);
            return new Rectangle(frame.getLocationOnScreen(), frame.getSize());
        });
    }

    /** Resizes the window (the image area grows with it). */
    void resize(int width, int height) {
        onEdt(() -> {
            frame.setSize(width, height);
            frame.validate();
            refresh(true);
        });
    }

    // ---- keys ------------------------------------------------------------------------------

    /** The image area's keys and the window's Ctrl keys; Ctrl+S, Ctrl+B and Ctrl+R in an editable window. */
    private void bindKeys() {
        JComponent root = frame.getRootPane();
        view.bindKeys(root);
        if (editable) {
            int window = JComponent.WHEN_IN_FOCUSED_WINDOW;
            int ctrl = InputEvent.CTRL_DOWN_MASK;
            SwingSupport.bind(root, window, "g-save", () -> editor.saveScene(false),
                    KeyStroke.getKeyStroke(KeyEvent.VK_S, ctrl));
            SwingSupport.bind(root, window, "g-build", editor::startBuild, KeyStroke.getKeyStroke(KeyEvent.VK_B, ctrl));
            SwingSupport.bind(root, window, "g-render", render::renderCurrent,
                    KeyStroke.getKeyStroke(KeyEvent.VK_R, ctrl));
        }
    }

    private PreviewRequest editorSource(PreviewRequest base) {
        return editor.source(base);
    }

    // ---- refresh --------------------------------------------------------------------------

    private void refreshNow() {
        refresh(true);
    }

    /** Brings every part up to the models; unless {@code force}, only when what is shown changed. */
    private void refresh(boolean force) {
        consolePane.refresh();
        long version = render.shown().version();
        if (!force && version == shownVersion) {
            return;
        }
        shownVersion = version;
        refreshTitle();
        layout.showStatus(render.shown().statusText());
        layout.showLegend(render.shown().legendText());
        layout.enableOwnRenders(renderer != null);
        render.refreshControls();
        editor.showRenderFailure(model.state() == PreviewModel.RenderState.FAILED ? model.message() : null);
        view.refreshView();
    }

    private void refreshTitle() {
        String title = model.title();
        if (editable) {
            frame.setTitle("lass preview - " + editor.document().title() + (title.contains(" - ") ? " - "
                    + title.substring(title.indexOf(" - ") + 3) : ""));
        } else if (!title.isEmpty()) {
            frame.setTitle("lass render - " + title);
        }
    }
}
