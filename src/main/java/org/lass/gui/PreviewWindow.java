package org.lass.gui;

import java.awt.BorderLayout;
import java.awt.Color;
import java.awt.Component;
import java.awt.Dimension;
import java.awt.Font;
import java.awt.GraphicsEnvironment;
import java.awt.Point;
import java.awt.Rectangle;
import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.PrintStream;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;

import javax.swing.AbstractAction;
import javax.swing.BorderFactory;
import javax.swing.DefaultComboBoxModel;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JComponent;
import javax.swing.JFileChooser;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSlider;
import javax.swing.JSplitPane;
import javax.swing.JTabbedPane;
import javax.swing.JTextArea;
import javax.swing.JToolBar;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;
import javax.swing.Timer;
import javax.swing.WindowConstants;
import javax.swing.filechooser.FileNameExtensionFilter;
import javax.swing.text.BadLocationException;

import org.lass.metrics.ImageBuffer;
import org.lass.metrics.ImageIo;
import org.lass.sampling.RenderSession;
import org.lass.scene.RenderStats;
import org.lass.scene.SceneException;
import org.lass.scene.SunflowLog;
import org.sunflow.core.Display;
import org.sunflow.system.UI;

/**
 * The preview window, in the manner of Sunflow's own: a scene editor (New, Open, Save, Save As,
 * Build), the image area (fit, zoom, 1:1, pan; views of the image, samples per pixel, refine
 * levels and error), Render / IPR / Cancel, a comparison of two policies, a console with
 * Sunflow's and lass's log, a pixel inspector, and a status line. It draws models
 * ({@link PreviewModel}, {@link CompareModel}, {@link ConsoleModel}, {@link SceneDocument},
 * {@link ZoomState}); renders run in a {@link PreviewRenderer} (own renders) or in the caller
 * ({@link #attach}).
 *
 * <p>Closing the window cancels the render and, for own renders, waits for its thread to end
 * before the window goes away, so no thread is left behind. Public methods may be called from
 * any thread (the screenshot tool drives the window through them).
 */
public final class PreviewWindow implements PreviewDriver {
    private static final int REFRESH_MILLIS = 100;

    private final PreviewModel model;
    private final PreviewModel modelB = new PreviewModel();
    private final CompareModel compare;
    private final ConsoleModel console = new ConsoleModel();
    private final PreviewRenderer renderer;
    private final Display display;
    private final RenderSession attachedSession;
    private final CountDownLatch closed = new CountDownLatch(1);
    private final AtomicBoolean closing = new AtomicBoolean();
    private final List<PolicyChoice> policies = new ArrayList<>();
    private volatile PreviewRequest request;
    private volatile boolean comparing;
    private final PixelInspection inspection;
    private boolean editable = true;
    private boolean renderFileItself;
    private PrintStream consoleStream;
    private PrintStream previousLogStream;

    private JFrame frame;
    private SceneEditor sceneEditor;
    private JTextArea consoleArea;
    private JTextArea inspectorArea;
    private JTabbedPane tabs;
    private ImagePanel imagePanel;
    private JLabel status;
    private JLabel legend;
    private JComboBox<PreviewModel.View> viewBox;
    private JComboBox<PolicyChoice> policyBox;
    private JComboBox<PolicyChoice> policyBBox;
    private JComboBox<CompareModel.Mode> modeBox;
    private JComboBox<Integer> verbosityBox;
    private JSlider wipeSlider;
    private final List<JComponent> ownRenderOnly = new ArrayList<>();
    private JButton cancelButton;
    private JButton saveImageButton;
    private Timer refreshTimer;
    private long shownVersion = -1;
    private long shownConsole = -1;
    private String shownFailure;
    private boolean updatingViews;

    private PreviewWindow(PreviewModel model, PreviewRenderer renderer, Display display, RenderSession attachedSession,
            PreviewRequest request) {
        this.model = model;
        this.renderer = renderer;
        this.display = display;
        this.attachedSession = attachedSession;
        this.request = request;
        this.compare = new CompareModel(model, modelB);
        this.inspection = new PixelInspection(renderer, this::setInspectorText);
        if (renderer != null) {
            renderer.log(console::lass);
        }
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
        PreviewRenderer renderer = new PreviewRenderer(model);
        PreviewRequest base = request != null ? request : template != null ? template
                : new PreviewRequest(null, PolicyChoice.defaults(), null, null, null);
        PreviewWindow window = new PreviewWindow(model, renderer, model, null, base);
        window.modelB.setReference(reference, referenceName);
        window.policies.addAll(choicesAround(base.policy()));
        window.build("lass preview");
        if (request != null && request.scene() != null) {
            window.loadEditor(request.scene());
            window.renderCurrent();
        } else {
            model.setMessage("write a scene or open one, then Render");
        }
        return window;
    }

    /** The policies offered: the one asked for first, then the built-in ones. */
    private static List<PolicyChoice> choicesAround(PolicyChoice asked) {
        List<PolicyChoice> list = new ArrayList<>();
        list.add(asked);
        for (PolicyChoice c : List.of(PolicyChoice.named("contrast", asked.threshold(), asked.label()),
                PolicyChoice.named("full", asked.threshold(), asked.label()),
                PolicyChoice.named("oracle", asked.threshold(), asked.label()), PolicyChoice.learn(),
                PolicyChoice.ipr())) {
            if (list.stream().noneMatch(p -> p.describe().equals(c.describe()))) {
                list.add(c);
            }
        }
        return list;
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
        PreviewWindow window = new PreviewWindow(model, null, new SessionDisplay(model, session), session, null);
        window.editable = false;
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
                    if (confirmDiscard("close the window")) {
                        close();
                    }
                }
            });
            frame.getContentPane().add(toolbars(), BorderLayout.NORTH);

            imagePanel = new ImagePanel(picture());
            imagePanel.onClick(this::pixelClicked);
            imagePanel.onZoom(() -> refresh(true));
            bindZoomKeys();

            sceneEditor = new SceneEditor(editable, this::refreshTitle);
            JScrollPane editorScroll = new JScrollPane(sceneEditor.area());
            editorScroll.setPreferredSize(new Dimension(330, 400));

            consoleArea = new JTextArea(6, 60);
            consoleArea.setEditable(false);
            consoleArea.setLineWrap(true);
            consoleArea.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 11));
            JPanel consolePane = new JPanel(new BorderLayout());
            JToolBar consoleBar = new JToolBar();
            consoleBar.setFloatable(false);
            consoleBar.add(new JLabel("Verbosity: "));
            verbosityBox = new JComboBox<>(new Integer[] {0, 1, 2, 3, 4});
            verbosityBox.setSelectedItem(SunflowLog.install().verbosity());
            verbosityBox.setMaximumSize(new Dimension(60, 30));
            verbosityBox.setToolTipText("0 none, 1 errors, 2 warnings, 3 information, 4 details");
            verbosityBox.addActionListener(e -> SunflowLog.install().verbosity((Integer) verbosityBox.getSelectedItem()));
            consoleBar.add(verbosityBox);
            consoleBar.add(button("Clear", e -> console.clear()));
            consolePane.add(consoleBar, BorderLayout.NORTH);
            consolePane.add(new JScrollPane(consoleArea), BorderLayout.CENTER);

            inspectorArea = new JTextArea(6, 60);
            inspectorArea.setEditable(false);
            inspectorArea.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 11));
            inspectorArea.setText("Click a pixel of a finished lass render to see its nodes.");
            tabs = new JTabbedPane();
            tabs.addTab("Console", consolePane);
            tabs.addTab("Inspector", new JScrollPane(inspectorArea));

            JSplitPane right = new JSplitPane(JSplitPane.VERTICAL_SPLIT, imagePanel, tabs);
            right.setResizeWeight(0.78);
            JSplitPane centre = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, editorScroll, right);
            centre.setResizeWeight(0.3);
            frame.getContentPane().add(centre, BorderLayout.CENTER);

            legend = new JLabel(" ");
            status = new JLabel(" ");
            legend.setBorder(BorderFactory.createEmptyBorder(2, 6, 2, 6));
            status.setBorder(BorderFactory.createEmptyBorder(2, 6, 4, 6));
            JPanel south = new JPanel(new BorderLayout());
            south.add(legend, BorderLayout.NORTH);
            south.add(status, BorderLayout.SOUTH);
            frame.getContentPane().add(south, BorderLayout.SOUTH);

            installConsole();
            refresh(true);
            frame.setSize(1180, 800);
            frame.setLocation(0, 0);
            frame.setVisible(true);

            refreshTimer = new Timer(REFRESH_MILLIS, e -> refresh(false));
            refreshTimer.start();
        });
    }

    private JComponent toolbars() {
        JToolBar file = new JToolBar();
        file.setFloatable(false);
        file.add(own(button("New", e -> newScene())));
        file.add(own(button("Open...", e -> chooseScene())));
        file.add(own(button("Save", e -> saveScene(false))));
        file.add(own(button("Save As...", e -> saveScene(true))));
        file.addSeparator();
        file.add(own(button("Build", e -> buildScene())));
        file.add(own(button("Render", e -> renderCurrent())));
        file.add(own(button("IPR", e -> renderIpr())));
        cancelButton = button("Cancel", e -> {
            model.requestCancel();
            modelB.requestCancel();
        });
        file.add(cancelButton);
        file.addSeparator();
        file.add(new JLabel(" Policy: "));
        policyBox = new JComboBox<>();
        policyBox.setPrototypeDisplayValue(PolicyChoice.defaults());
        policyBox.setPreferredSize(new Dimension(250, 26));
        policyBox.setMaximumSize(new Dimension(250, 30));
        file.add(own(policyBox));
        file.addSeparator();
        saveImageButton = button("Save image...", e -> chooseSaveTarget());
        file.add(saveImageButton);
        file.add(button("Reference...", e -> chooseReference()));
        file.add(own(button("Full reference", e -> renderReference())));

        JToolBar view = new JToolBar();
        view.setFloatable(false);
        view.add(new JLabel(" View: "));
        viewBox = new JComboBox<>();
        viewBox.setMaximumSize(new Dimension(200, 30));
        viewBox.addActionListener(e -> viewChosen());
        view.add(viewBox);
        view.addSeparator();
        view.add(button("Fit", e -> zoomFit()));
        view.add(button("1:1", e -> zoomActual()));
        view.add(button("Zoom +", e -> zoomStep(1)));
        view.add(button("Zoom -", e -> zoomStep(-1)));
        view.addSeparator();
        view.add(new JLabel(" Compare with: "));
        policyBBox = new JComboBox<>();
        policyBBox.setPreferredSize(new Dimension(250, 26));
        policyBBox.setMaximumSize(new Dimension(250, 30));
        view.add(own(policyBBox));
        view.add(own(button("Compare", e -> compareCurrent())));
        modeBox = new JComboBox<>(CompareModel.Mode.values());
        modeBox.setSelectedItem(compare.mode());
        modeBox.setMaximumSize(new Dimension(150, 30));
        modeBox.addActionListener(e -> {
            compare.setMode((CompareModel.Mode) modeBox.getSelectedItem());
            refresh(true);
        });
        view.add(modeBox);
        wipeSlider = new JSlider(0, 100, 50);
        wipeSlider.setMaximumSize(new Dimension(140, 30));
        wipeSlider.setToolTipText("Wipe position");
        wipeSlider.addChangeListener(e -> {
            compare.setWipe(wipeSlider.getValue() / 100.0);
            refresh(true);
        });
        view.add(wipeSlider);

        DefaultComboBoxModel<PolicyChoice> a = (DefaultComboBoxModel<PolicyChoice>) policyBox.getModel();
        DefaultComboBoxModel<PolicyChoice> b = (DefaultComboBoxModel<PolicyChoice>) policyBBox.getModel();
        for (PolicyChoice c : policies) {
            a.addElement(c);
            if (!c.isIpr()) {
                b.addElement(c);
            }
        }
        policyBox.setRenderer(new javax.swing.DefaultListCellRenderer() {
            private static final long serialVersionUID = 1L;

            @Override
            public Component getListCellRendererComponent(javax.swing.JList<?> list, Object value, int index,
                    boolean selected, boolean focus) {
                return super.getListCellRendererComponent(list,
                        value instanceof PolicyChoice p ? p.describe() : value, index, selected, focus);
            }
        });
        policyBBox.setRenderer(policyBox.getRenderer());
        String wanted = b.getSize() > 0 && b.getElementAt(0).isLearn() ? "contrast" : PolicyChoice.LEARN;
        for (int i = 0; i < b.getSize(); i++) {
            if (b.getElementAt(i).policyName().equals(wanted) && b.getElementAt(i).model() == null) {
                policyBBox.setSelectedIndex(i);
                break;
            }
        }
        JPanel bars = new JPanel(new BorderLayout());
        bars.add(file, BorderLayout.NORTH);
        bars.add(view, BorderLayout.SOUTH);
        return bars;
    }

    private JComponent own(JComponent c) {
        ownRenderOnly.add(c);
        return c;
    }

    private static JButton button(String text, java.awt.event.ActionListener action) {
        JButton b = new JButton(text);
        b.setFocusable(false);
        b.addActionListener(action);
        return b;
    }

    private void bindZoomKeys() {
        bind(imagePanel, JComponent.WHEN_FOCUSED, "zoom-in", () -> zoomStep(1), KeyStroke.getKeyStroke('+'),
                KeyStroke.getKeyStroke('='), KeyStroke.getKeyStroke(KeyEvent.VK_ADD, 0));
        bind(imagePanel, JComponent.WHEN_FOCUSED, "zoom-out", () -> zoomStep(-1), KeyStroke.getKeyStroke('-'),
                KeyStroke.getKeyStroke(KeyEvent.VK_SUBTRACT, 0));
        bind(imagePanel, JComponent.WHEN_FOCUSED, "fit", this::zoomFit, KeyStroke.getKeyStroke('f'),
                KeyStroke.getKeyStroke('0'));
        bind(imagePanel, JComponent.WHEN_FOCUSED, "actual", this::zoomActual, KeyStroke.getKeyStroke('1'));
        bind(imagePanel, JComponent.WHEN_FOCUSED, "left", () -> pan(40, 0), KeyStroke.getKeyStroke(KeyEvent.VK_LEFT, 0));
        bind(imagePanel, JComponent.WHEN_FOCUSED, "right", () -> pan(-40, 0),
                KeyStroke.getKeyStroke(KeyEvent.VK_RIGHT, 0));
        bind(imagePanel, JComponent.WHEN_FOCUSED, "up", () -> pan(0, 40), KeyStroke.getKeyStroke(KeyEvent.VK_UP, 0));
        bind(imagePanel, JComponent.WHEN_FOCUSED, "down", () -> pan(0, -40), KeyStroke.getKeyStroke(KeyEvent.VK_DOWN, 0));
        JComponent root = frame.getRootPane();
        int ctrl = InputEvent.CTRL_DOWN_MASK;
        bind(root, JComponent.WHEN_IN_FOCUSED_WINDOW, "g-zoom-in", () -> zoomStep(1),
                KeyStroke.getKeyStroke(KeyEvent.VK_EQUALS, ctrl), KeyStroke.getKeyStroke(KeyEvent.VK_PLUS, ctrl));
        bind(root, JComponent.WHEN_IN_FOCUSED_WINDOW, "g-zoom-out", () -> zoomStep(-1),
                KeyStroke.getKeyStroke(KeyEvent.VK_MINUS, ctrl));
        bind(root, JComponent.WHEN_IN_FOCUSED_WINDOW, "g-fit", this::zoomFit, KeyStroke.getKeyStroke(KeyEvent.VK_0, ctrl));
        bind(root, JComponent.WHEN_IN_FOCUSED_WINDOW, "g-actual", this::zoomActual,
                KeyStroke.getKeyStroke(KeyEvent.VK_1, ctrl));
        if (editable) {
            bind(root, JComponent.WHEN_IN_FOCUSED_WINDOW, "g-save", () -> saveScene(false),
                    KeyStroke.getKeyStroke(KeyEvent.VK_S, ctrl));
            bind(root, JComponent.WHEN_IN_FOCUSED_WINDOW, "g-build", this::buildScene,
                    KeyStroke.getKeyStroke(KeyEvent.VK_B, ctrl));
            bind(root, JComponent.WHEN_IN_FOCUSED_WINDOW, "g-render", this::renderCurrent,
                    KeyStroke.getKeyStroke(KeyEvent.VK_R, ctrl));
        }
    }

    private static void bind(JComponent c, int when, String name, Runnable action, KeyStroke... keys) {
        for (KeyStroke k : keys) {
            c.getInputMap(when).put(k, name);
        }
        c.getActionMap().put(name, new AbstractAction() {
            private static final long serialVersionUID = 1L;

            @Override
            public void actionPerformed(ActionEvent e) {
                action.run();
            }
        });
    }

    /** Sunflow's log and lass's messages into the console (and still to standard error). */
    private void installConsole() {
        SunflowLog log = SunflowLog.install();
        previousLogStream = log.stream();
        consoleStream = console.stream(previousLogStream);
        log.stream(consoleStream);
    }

    private ImagePanel.Picture picture() {
        return new ImagePanel.Picture() {
            @Override
            public BufferedImage image() {
                return comparing ? compare.image() : model.viewImage();
            }

            @Override
            public List<int[]> marks() {
                if (comparing || model.view() != PreviewModel.View.IMAGE) {
                    return List.of();
                }
                return model.bucketsInProgress();
            }
        };
    }

    // ---- what callers use -----------------------------------------------------------------

    /** The model the window draws (policy A). */
    public PreviewModel model() {
        return model;
    }

    /** The second render of a comparison. */
    public PreviewModel modelB() {
        return modelB;
    }

    public CompareModel compare() {
        return compare;
    }

    public ConsoleModel console() {
        return console;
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
        requireOwn();
        request = Objects.requireNonNull(next, "request");
        comparing = false;
        model.setSharedRange(Double.NaN, Double.NaN);
        renderer.start(next);
    }

    /** Renders the editor's text with the chosen policy (as Render does). */
    public void renderCurrent() {
        requireOwn();
        PreviewRequest next = currentRequest(selectedPolicy());
        if (next == null) {
            model.setMessage("nothing to render: write a scene or open one");
            return;
        }
        render(next);
    }

    /** A quick look with Sunflow's progressive sampler (as IPR does). */
    public void renderIpr() {
        requireOwn();
        PreviewRequest next = currentRequest(PolicyChoice.ipr());
        if (next != null) {
            render(next);
        }
    }

    /**
     * Renders the editor's text with policy {@code a} into the main model and then with {@code b}
     * into the second, one after the other, and shows them compared.
     */
    public void compare(PolicyChoice a, PolicyChoice b) {
        requireOwn();
        PreviewRequest first = currentRequest(a);
        if (first == null) {
            model.setMessage("nothing to compare: write a scene or open one");
            return;
        }
        request = first;
        comparing = true;
        renderer.startAll(List.of(new PreviewRenderer.Step(first, model),
                new PreviewRenderer.Step(first.withPolicy(b), modelB)));
    }

    /**
     * Renders the editor's scene with the full policy (Sunflow's aa max everywhere) and makes it
     * the reference of both renders: PSNR in the status line and the error view.
     */
    public void renderReference() {
        requireOwn();
        PolicyChoice current = selectedPolicy();
        PreviewRequest full = currentRequest(PolicyChoice.named("full", current.threshold(), current.label()));
        if (full == null) {
            model.setMessage("nothing to render: write a scene or open one");
            return;
        }
        PreviewModel scratch = new PreviewModel();
        renderer.startAll(List.of(new PreviewRenderer.Step(full, scratch)));
        renderer.submit(() -> {
            if (scratch.state() == PreviewModel.RenderState.DONE) {
                setReference(scratch.linearImage(), "the full render");
            } else {
                console.lass("the reference render ended " + scratch.statusText());
            }
        });
    }

    private void compareCurrent() {
        PolicyChoice b = (PolicyChoice) policyBBox.getSelectedItem();
        if (b != null) {
            compare(selectedPolicy(), b);
        }
    }

    /** Stops comparing: the image area shows the main render again. */
    public void showSingle() {
        comparing = false;
        onEdt(() -> refresh(true));
    }

    /** The compare mode (as the mode selector does). */
    public void setCompareMode(CompareModel.Mode mode) {
        onEdt(() -> {
            modeBox.setSelectedItem(mode);
            compare.setMode(mode);
            refresh(true);
        });
    }

    /** The policy chosen in the policy box (Render's). */
    public PolicyChoice policy() {
        return selectedPolicy();
    }

    private PolicyChoice selectedPolicy() {
        AtomicReference<PolicyChoice> chosen = new AtomicReference<>();
        onEdt(() -> chosen.set((PolicyChoice) policyBox.getSelectedItem()));
        return chosen.get() != null ? chosen.get() : request.policy();
    }

    /** The request for the editor's text now (null when there is nothing to render). */
    private PreviewRequest currentRequest(PolicyChoice policy) {
        AtomicReference<PreviewRequest> next = new AtomicReference<>();
        onEdt(() -> {
            PreviewRequest base = request.withPolicy(policy);
            SceneDocument document = sceneEditor.document();
            if (editable && !renderFileItself && (!document.text().isBlank() || document.file() != null)) {
                next.set(base.withSource(document.snapshot()));
            } else if (base.scene() != null) {
                next.set(base);
            }
        });
        return next.get();
    }

    private void requireOwn() {
        if (renderer == null) {
            throw new IllegalStateException("this window shows a render driven elsewhere");
        }
    }

    /** Waits until the current own jobs ended (at most {@code millis}, 0 forever); true when they did. */
    public boolean awaitRender(long millis) throws InterruptedException {
        return renderer == null || renderer.awaitIdle(millis);
    }

    /** Switches the view (as the view selector does). */
    public void setView(PreviewModel.View view) {
        onEdt(() -> {
            if (comparing) {
                compare.setView(view);
            } else {
                model.setView(view);
            }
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

    // ---- editor ---------------------------------------------------------------------------

    /** The editor's text. */
    public String editorText() {
        AtomicReference<String> text = new AtomicReference<>();
        onEdt(() -> text.set(sceneEditor.text()));
        return text.get();
    }

    /** Replaces the editor's text (as typing would). */
    public void setEditorText(String text) {
        onEdt(() -> sceneEditor.setText(text));
    }

    /** The scene in the editor. */
    public SceneDocument document() {
        AtomicReference<SceneDocument> d = new AtomicReference<>();
        onEdt(() -> d.set(sceneEditor.document()));
        return d.get();
    }

    /** Opens {@code file} into the editor (as Open does, without rendering). */
    public void loadEditor(Path file) {
        onEdt(() -> {
            try {
                setDocument(SceneDocument.open(file));
            } catch (IOException e) {
                // Binary or Sunflow-ASCII (.scb, .sca), or unreadable for the editor: render the file itself.
                setDocument(SceneDocument.untitled());
                request = request.withScene(file);
                renderFileItself = true;
                console.lass(e.getMessage());
                sceneEditor.showNote("% " + e.getMessage() + "\n% Render renders the file itself.");
            }
        });
    }

    private void setDocument(SceneDocument next) {
        sceneEditor.show(next);
        renderFileItself = false;
        if (next.file() != null) {
            request = request.withScene(next.file());
        }
        refresh(true);
    }

    /** Saves the editor's text to {@code target} atomically (as Save As does). */
    public void saveSceneAs(Path target) throws IOException {
        AtomicReference<IOException> failure = new AtomicReference<>();
        onEdt(() -> {
            try {
                sceneEditor.document().saveAs(target);
                request = request.withScene(target);
                console.lass("saved " + target);
                refreshTitle();
            } catch (IOException e) {
                failure.set(e);
            }
        });
        if (failure.get() != null) {
            throw failure.get();
        }
    }

    /**
     * Builds the editor's text (as Build does) and waits for it: null when the scene built, else
     * the one-line problem, which the console shows and whose line the editor highlights. A
     * failed build leaves the image as it was.
     */
    public String build() throws InterruptedException {
        CompletableFuture<String> result = startBuild();
        try {
            return result.get();
        } catch (java.util.concurrent.ExecutionException e) {
            throw new IllegalStateException(e.getCause());
        }
    }

    private void buildScene() {
        startBuild();
    }

    private CompletableFuture<String> startBuild() {
        requireOwn();
        CompletableFuture<String> result = new CompletableFuture<>();
        AtomicReference<SceneText> text = new AtomicReference<>();
        onEdt(() -> text.set(sceneEditor.document().snapshot()));
        renderer.submit(() -> {
            String problem = null;
            try {
                text.get().load();
                console.lass("built " + text.get().name() + ": no problems");
            } catch (SceneException | IllegalArgumentException e) {
                problem = PreviewRenderer.oneLine(e);
                int line = SceneText.lineOf(problem, text.get().text());
                console.lass("build failed" + (line > 0 ? " at line " + line : "") + ": " + problem);
            }
            String shown = problem;
            SwingUtilities.invokeLater(() -> {
                if (shown == null) {
                    sceneEditor.clearErrorLine();
                    model.setMessage("built " + text.get().name());
                } else {
                    sceneEditor.highlightLine(SceneText.lineOf(shown, text.get().text()));
                    model.setMessage("build failed: " + shown);
                }
            });
            result.complete(problem);
        });
        return result;
    }

    /** The editor line highlighted as an error (1-based), or 0. */
    public int highlightedLine() {
        AtomicReference<Integer> line = new AtomicReference<>(0);
        onEdt(() -> line.set(sceneEditor.highlightedLine()));
        return line.get();
    }

    private boolean confirmDiscard(String what) {
        SceneDocument document = sceneEditor.document();
        if (!editable || !document.isDirty() || !frame.isShowing()) {
            return true;
        }
        int answer = JOptionPane.showConfirmDialog(frame, document.title() + " has unsaved changes. Discard them and "
                + what + "?", "lass preview", JOptionPane.OK_CANCEL_OPTION, JOptionPane.WARNING_MESSAGE);
        return answer == JOptionPane.OK_OPTION;
    }

    private void newScene() {
        if (confirmDiscard("start a new scene")) {
            setDocument(SceneDocument.untitled());
        }
    }

    private void chooseScene() {
        if (!confirmDiscard("open another scene")) {
            return;
        }
        Path current = sceneEditor.document().file();
        JFileChooser chooser = new JFileChooser(current != null
                ? current.toAbsolutePath().getParent().toFile() : new java.io.File("."));
        chooser.setFileFilter(new FileNameExtensionFilter("Sunflow scenes (.sc, .java)", "sc", "java"));
        if (chooser.showOpenDialog(frame) == JFileChooser.APPROVE_OPTION) {
            Path scene = chooser.getSelectedFile().toPath();
            try {
                setDocument(SceneDocument.open(scene));
                renderCurrent();
            } catch (IOException e) {
                model.setMessage("error: " + e.getMessage());
                console.lass("error: " + e.getMessage());
            }
        }
    }

    private void saveScene(boolean choose) {
        Path target = sceneEditor.document().file();
        if (choose || target == null) {
            JFileChooser chooser = new JFileChooser(target != null ? target.toAbsolutePath().getParent().toFile()
                    : new java.io.File("."));
            chooser.setFileFilter(new FileNameExtensionFilter("Sunflow scenes (.sc, .java)", "sc", "java"));
            if (chooser.showSaveDialog(frame) != JFileChooser.APPROVE_OPTION) {
                return;
            }
            target = chooser.getSelectedFile().toPath();
            String name = target.getFileName().toString();
            if (!name.endsWith(".sc") && !name.endsWith(".java")) {
                target = target.resolveSibling(name + ".sc");
            }
        }
        try {
            saveSceneAs(target);
            model.setMessage("saved " + target);
        } catch (IOException e) {
            model.setMessage("error: " + e.getMessage());
            console.lass("error: " + e.getMessage());
        }
    }

    // ---- zoom and inspector ---------------------------------------------------------------

    /** Fits the image into the image area (as Fit does). */
    public void zoomFit() {
        onEdt(() -> {
            imagePanel.zoom().fit();
            refresh(true);
        });
    }

    /** One image pixel per screen pixel (as 1:1 does). */
    public void zoomActual() {
        onEdt(() -> {
            imagePanel.syncZoom();
            imagePanel.zoom().actualSize();
            refresh(true);
        });
    }

    /** Zooms in ({@code steps > 0}) or out about the image area's centre. */
    public void zoomStep(double steps) {
        onEdt(() -> {
            ZoomState z = imagePanel.zoom();
            imagePanel.syncZoom();
            z.zoom(steps, z.viewWidth() / 2.0, z.viewHeight() / 2.0);
            refresh(true);
        });
    }

    private void pan(double dx, double dy) {
        imagePanel.zoom().pan(dx, dy);
        refresh(true);
    }

    /** A copy of the zoom as painted now. */
    public ZoomState zoomState() {
        AtomicReference<ZoomState> copy = new AtomicReference<>();
        onEdt(() -> {
            refresh(true);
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
            copy.set(c);
        });
        return copy.get();
    }

    /** The picture the image area shows now (view or comparison), unscaled. */
    public BufferedImage shownPicture() {
        AtomicReference<BufferedImage> image = new AtomicReference<>();
        onEdt(() -> image.set(picture().image()));
        return image.get();
    }

    private void pixelClicked(int x, int y) {
        PixelInspection.Pick pick = PixelInspection.pick(x, y, comparing, compare, model, modelB);
        inspection.inspect(pick.target(), pick.x(), pick.y());
    }

    /**
     * Inspects pixel (x, y) of {@code target}'s last render (as a click does) and waits for the
     * report; null when that render cannot be inspected (none yet, not finished, Sunflow's ipr).
     */
    public PixelInspector.PixelReport inspectAndWait(PreviewModel target, int x, int y) throws InterruptedException {
        CompletableFuture<PixelInspector.PixelReport> done = inspection.inspect(target, x, y);
        try {
            return done.get(60, TimeUnit.SECONDS);
        } catch (java.util.concurrent.ExecutionException | java.util.concurrent.TimeoutException e) {
            throw new IllegalStateException("the inspector failed: " + e, e);
        }
    }

    /** The last inspector report, or null. */
    public PixelInspector.PixelReport lastInspection() {
        return inspection.last();
    }

    private void setInspectorText(String text) {
        SwingUtilities.invokeLater(() -> {
            inspectorArea.setText(text);
            inspectorArea.setCaretPosition(0);
            tabs.setSelectedIndex(1);
        });
    }

    /** Shows the console tab. */
    public void showConsole() {
        onEdt(() -> tabs.setSelectedIndex(0));
    }

    // ---- screen positions (for screenshots) -----------------------------------------------

    /** The image area's rectangle on screen (the whole viewport of the zoom). */
    public Rectangle imageAreaOnScreen() {
        AtomicReference<Rectangle> area = new AtomicReference<>();
        onEdt(() -> {
            refresh(true);
            Point origin = imagePanel.getLocationOnScreen();
            area.set(new Rectangle(origin.x, origin.y, imagePanel.getWidth(), imagePanel.getHeight()));
        });
        return area.get();
    }

    /** The screen rectangle where the picture is drawn (the part of the image area it covers). */
    public Rectangle viewAreaOnScreen() {
        AtomicReference<Rectangle> area = new AtomicReference<>();
        onEdt(() -> {
            refresh(true);
            imagePanel.syncZoom();
            Rectangle r = imagePanel.zoom().imageOnScreen();
            Point origin = imagePanel.getLocationOnScreen();
            area.set(new Rectangle(origin.x + r.x, origin.y + r.y, r.width, r.height));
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

    /** Resizes the window (the image area grows with it). */
    public void setWindowSize(int width, int height) {
        onEdt(() -> {
            frame.setSize(width, height);
            frame.validate();
            refresh(true);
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
        modelB.requestCancel();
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
                    SunflowLog log = SunflowLog.install();
                    if (consoleStream != null && log.stream() == consoleStream) {
                        log.stream(previousLogStream);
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
        long version = comparing ? compare.version() : model.version();
        long consoleVersion = console.version();
        if (consoleVersion != shownConsole) {
            shownConsole = consoleVersion;
            consoleArea.setText(console.text());
            try {
                int last = Math.max(0, consoleArea.getLineCount() - 1);
                consoleArea.setCaretPosition(consoleArea.getLineStartOffset(last));
            } catch (BadLocationException e) {
                consoleArea.setCaretPosition(0);
            }
        }
        if (!force && version == shownVersion) {
            return;
        }
        shownVersion = version;
        refreshTitle();
        status.setText(comparing ? compare.statusText() : model.statusText());
        legend.setText(html(comparing ? "Comparing (" + compare.mode() + "). " + model.legendText() : model.legendText()));
        updateViewChoices();
        boolean busy = model.state().busy() || modelB.state().busy();
        for (JComponent c : ownRenderOnly) {
            c.setEnabled(renderer != null);
        }
        cancelButton.setEnabled(busy);
        saveImageButton.setEnabled(model.hasImage());
        modeBox.setEnabled(comparing);
        wipeSlider.setVisible(comparing && compare.mode() == CompareModel.Mode.WIPE);
        String failure = model.state() == PreviewModel.RenderState.FAILED ? model.message() : null;
        if (failure != null && !failure.equals(shownFailure)) {
            sceneEditor.highlightLine(SceneText.lineOf(failure, sceneEditor.document().text()));
        }
        shownFailure = failure;
        imagePanel.repaint();
    }

    private void refreshTitle() {
        String title = model.title();
        String prefix = renderer == null ? "lass render - " : "lass preview - ";
        if (renderer != null && editable) {
            frame.setTitle(prefix + sceneEditor.document().title() + (title.contains(" - ") ? " - "
                    + title.substring(title.indexOf(" - ") + 3) : ""));
        } else if (!title.isEmpty()) {
            frame.setTitle(prefix + title);
        }
    }

    private static String html(String text) {
        String escaped = text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
        return "<html><body style='width: 900px'>" + escaped + "</body></html>";
    }

    private void updateViewChoices() {
        List<PreviewModel.View> views = new ArrayList<>(model.availableViews());
        if (comparing) {
            views.retainAll(modelB.availableViews());
        }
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
                if (comparing) {
                    compare.setView(chosen);
                } else {
                    model.setView(chosen);
                }
            } catch (IllegalArgumentException e) {
                model.setMessage(e.getMessage());
            }
            refresh(true);
        }
    }

    private void chooseReference() {
        JFileChooser chooser = new JFileChooser();
        chooser.setFileFilter(new FileNameExtensionFilter("PNG images", "png"));
        if (chooser.showOpenDialog(frame) != JFileChooser.APPROVE_OPTION) {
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
    public void setReference(ImageBuffer reference, String name) {
        compare.setReference(reference, name);
        console.lass("reference " + name);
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
