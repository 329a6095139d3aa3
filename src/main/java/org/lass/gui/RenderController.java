package org.lass.gui;

import static org.lass.gui.SwingSupport.button;
import static org.lass.gui.SwingSupport.onEdt;
import static org.lass.gui.SwingSupport.onEdtGet;

import java.awt.Component;
import java.awt.Dimension;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.function.UnaryOperator;

import javax.swing.DefaultComboBoxModel;
import javax.swing.DefaultListCellRenderer;
import javax.swing.JButton;
import javax.swing.JComboBox;
import javax.swing.JFileChooser;
import javax.swing.JList;
import javax.swing.JSlider;
import javax.swing.JTextField;
import javax.swing.filechooser.FileNameExtensionFilter;

import org.lass.metrics.ImageBuffer;
import org.lass.metrics.ImageIo;
import org.lass.render.Checks;
import org.lass.render.UsageException;
import org.lass.sampling.Policies;
import org.lass.sampling.RenderSession;
import org.lass.scene.RenderStats;
import org.sunflow.core.Display;

/**
 * The preview window's render and compare controller: Render, IPR, Compare and Full reference
 * through the window's {@link PreviewRenderer} (or the end of a render driven elsewhere, for an
 * attached window), Cancel, the policy choices, the compare mode and wipe, the reference and
 * Save image, and the status and legend lines of what is shown (one render, or the comparison).
 * It owns those controls; the window lays them out. Methods may be called from any thread.
 */
final class RenderController {
    private final PreviewModel model;
    private final PreviewModel modelB;
    private final CompareModel compare;
    private final ConsoleModel console;
    private final PreviewRenderer renderer;
    private final Display display;
    private final RenderSession attachedSession;
    private final UnaryOperator<PreviewRequest> source;
    private final Component parent;
    private final Runnable refresh;
    private volatile PreviewRequest request;
    private volatile boolean comparing;

    private final JComboBox<PolicyChoice> policyBox = new JComboBox<>();
    private final JComboBox<PolicyChoice> policyBBox = new JComboBox<>();
    private final JTextField qualityField = new JTextField(5);
    private final JComboBox<CompareModel.Mode> modeBox = new JComboBox<>(CompareModel.Mode.values());
    private final JSlider wipeSlider = new JSlider(0, 100, 50);
    private final JButton cancelButton;
    private final JButton saveImageButton;

    /**
     * Swing thread only.
     *
     * @param renderer the window's own renderer, or null for a render driven elsewhere
     * @param display what the render writes into: {@code model}, or for an attached window its session display
     * @param attachedSession the session of a render driven elsewhere, or null
     * @param request the settings renders start from (its policy is offered first), or null when attached
     * @param source the request on the editor's text now (or null for nothing to render)
     * @param parent the dialogs' parent
     * @param refresh redraws the window
     */
    RenderController(PreviewModel model, PreviewModel modelB, CompareModel compare, ConsoleModel console,
            PreviewRenderer renderer, Display display, RenderSession attachedSession, PreviewRequest request,
            UnaryOperator<PreviewRequest> source, Component parent, Runnable refresh) {
        this.model = model;
        this.modelB = modelB;
        this.compare = compare;
        this.console = console;
        this.renderer = renderer;
        this.display = display;
        this.attachedSession = attachedSession;
        this.request = request;
        this.source = source;
        this.parent = parent;
        this.refresh = refresh;
        cancelButton = button("Cancel", e -> cancel());
        saveImageButton = button("Save image...", e -> chooseSaveTarget());
        policyBox.setPrototypeDisplayValue(PolicyChoice.defaults());
        policyBox.setPreferredSize(new Dimension(250, 26));
        policyBox.setMaximumSize(new Dimension(250, 30));
        policyBBox.setPreferredSize(new Dimension(250, 26));
        policyBBox.setMaximumSize(new Dimension(250, 30));
        modeBox.setSelectedItem(compare.mode());
        modeBox.setMaximumSize(new Dimension(150, 30));
        modeBox.addActionListener(e -> {
            compare.setMode((CompareModel.Mode) modeBox.getSelectedItem());
            refresh.run();
        });
        wipeSlider.setMaximumSize(new Dimension(140, 30));
        wipeSlider.setToolTipText("Wipe position");
        wipeSlider.addChangeListener(e -> {
            compare.setWipe(wipeSlider.getValue() / 100.0);
            refresh.run();
        });
        qualityField.setMaximumSize(new Dimension(70, 30));
        qualityField.setToolTipText("Render to this PSNR (dB, in (0, 100]) against full depth, as render --quality:"
                + " --learn learns to it, a model matches its cutoff to it. Empty: off.");
        Double asked = request == null ? null : request.policy().policy().quality();
        qualityField.setText(asked == null ? "" : String.valueOf(asked));
        offerPolicies(request == null ? List.of() : choicesAround(request.policy().withQuality(null)));
        policyBox.addActionListener(e -> refreshControls());
    }

    /** The policies offered: the one asked for first, then the built-in ones. */
    private static List<PolicyChoice> choicesAround(PolicyChoice asked) {
        List<PolicyChoice> list = new ArrayList<>();
        list.add(asked);
        for (PolicyChoice c : List.of(PolicyChoice.builtIn(Policies.CONTRAST), PolicyChoice.builtIn(Policies.FULL),
                PolicyChoice.builtIn(Policies.ORACLE), PolicyChoice.learn(), PolicyChoice.ipr())) {
            if (!list.contains(c)) {
                list.add(c);
            }
        }
        return list;
    }

    /** Fills the policy boxes (B without ipr) and picks B: learn, or contrast when A is learn. */
    private void offerPolicies(List<PolicyChoice> policies) {
        DefaultComboBoxModel<PolicyChoice> a = (DefaultComboBoxModel<PolicyChoice>) policyBox.getModel();
        DefaultComboBoxModel<PolicyChoice> b = (DefaultComboBoxModel<PolicyChoice>) policyBBox.getModel();
        for (PolicyChoice c : policies) {
            a.addElement(c);
            if (!c.isIpr()) {
                b.addElement(c);
            }
        }
        policyBox.setRenderer(new DefaultListCellRenderer() {
            private static final long serialVersionUID = 1L;

            @Override
            public Component getListCellRendererComponent(JList<?> list, Object value, int index,
                    boolean selected, boolean focus) {
                return super.getListCellRendererComponent(list,
                        value instanceof PolicyChoice p ? p.describe() : value, index, selected, focus);
            }
        });
        policyBBox.setRenderer(policyBox.getRenderer());
        boolean learnFirst = b.getSize() > 0 && b.getElementAt(0).isLearn();
        for (int i = 0; i < b.getSize(); i++) {
            PolicyChoice c = b.getElementAt(i);
            if (learnFirst ? c.is(Policies.CONTRAST) : c.equals(PolicyChoice.learn())) {
                policyBBox.setSelectedIndex(i);
                break;
            }
        }
    }

    // ---- the controls, for the window's layout -------------------------------------------

    JComboBox<PolicyChoice> policyBox() {
        return policyBox;
    }

    JComboBox<PolicyChoice> policyBBox() {
        return policyBBox;
    }

    /** The quality target in dB for the policies that take one ({@code --learn}, a model); empty: off. */
    JTextField qualityField() {
        return qualityField;
    }

    JComboBox<CompareModel.Mode> modeBox() {
        return modeBox;
    }

    JSlider wipeSlider() {
        return wipeSlider;
    }

    JButton cancelButton() {
        return cancelButton;
    }

    JButton saveImageButton() {
        return saveImageButton;
    }

    // ---- what is shown --------------------------------------------------------------------

    /** Whether the image area shows the comparison (else the main render). */
    boolean comparing() {
        return comparing;
    }

    /** Moves with every change of what is shown. */
    long version() {
        return comparing ? compare.version() : model.version();
    }

    String statusText() {
        return comparing ? compare.statusText() : model.statusText();
    }

    String legendText() {
        String legend = model.views().legendText();
        return comparing ? "Comparing (" + compare.mode() + "). " + legend : legend;
    }

    /** Enables the controls for the state of the renders. Swing thread. */
    void refreshControls() {
        boolean busy = model.state().busy() || modelB.state().busy();
        cancelButton.setEnabled(busy);
        saveImageButton.setEnabled(model.hasImage());
        modeBox.setEnabled(comparing);
        if (renderer != null) {
            PolicyChoice chosen = (PolicyChoice) policyBox.getSelectedItem();
            qualityField.setEnabled(chosen != null && chosen.takesQuality());
        }
        wipeSlider.setVisible(comparing && compare.mode() == CompareModel.Mode.WIPE);
    }

    /** Renders from now on name this scene file (it was opened, saved, or is rendered itself). */
    void sceneFileChanged(Path file) {
        request = request.withScene(file);
    }

    // ---- a render driven elsewhere --------------------------------------------------------

    Display display() {
        return display;
    }

    /** The caller-driven render returned; {@code stats} may be null when unknown. */
    void renderFinished(RenderStats stats) {
        if (display instanceof SessionDisplay sessionDisplay) {
            sessionDisplay.bindFinal();
        }
        RenderSession s = attachedSession;
        Double spp = s != null && s.settings() != null ? s.primarySamplesPerPixel()
                : stats != null ? stats.primarySamplesPerPixel() : null;
        model.renderFinished(new PreviewModel.Cost(spp, stats == null ? null : stats.totalRays(),
                s == null ? null : s.counters()));
    }

    void renderFailed(String reason) {
        model.renderFailed(reason);
    }

    // ---- own renders ----------------------------------------------------------------------

    /** Cancel: both renders stop after their buckets in progress. */
    void cancel() {
        model.requestCancel();
        modelB.requestCancel();
    }

    /** Starts a render of {@code next} (cancelling and waiting for the one running). */
    void render(PreviewRequest next) {
        requireOwn();
        request = Objects.requireNonNull(next, "request");
        comparing = false;
        model.views().shareRange(Double.NaN, Double.NaN);
        renderer.start(next);
    }

    /** Renders the editor's text with the chosen policy (as Render does). */
    void renderCurrent() {
        requireOwn();
        PolicyChoice chosen;
        try {
            chosen = policy();
        } catch (UsageException e) {
            refuse(e);
            return;
        }
        PreviewRequest next = currentRequest(chosen);
        if (next == null) {
            model.setMessage("nothing to render: write a scene or open one");
            return;
        }
        render(next);
    }

    /** A quick look with Sunflow's progressive sampler (as IPR does). */
    void renderIpr() {
        requireOwn();
        PreviewRequest next = currentRequest(PolicyChoice.ipr());
        if (next != null) {
            render(next);
        }
    }

    /** Compare: the policy against the one chosen in Compare with. */
    void compareChosen() {
        PolicyChoice b = onEdtGet(() -> (PolicyChoice) policyBBox.getSelectedItem());
        if (b != null) {
            try {
                compare(policy(), targeted(b));
            } catch (UsageException e) {
                refuse(e);
            }
        }
    }

    /**
     * Renders the editor's text with policy {@code a} into the main model and then with {@code b}
     * into the second, one after the other, and shows them compared.
     */
    void compare(PolicyChoice a, PolicyChoice b) {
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
    void renderReference() {
        requireOwn();
        PreviewRequest full = currentRequest(PolicyChoice.builtIn(Policies.FULL));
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

    /** The compare mode (as the mode selector does). */
    void setCompareMode(CompareModel.Mode mode) {
        onEdt(() -> {
            modeBox.setSelectedItem(mode);
            compare.setMode(mode);
            refresh.run();
        });
    }

    /**
     * The policy chosen in the policy box (Render's), with the quality field's target when it takes one.
     *
     * @throws UsageException for a bad target, with render's message
     */
    PolicyChoice policy() {
        PolicyChoice chosen = onEdtGet(() -> (PolicyChoice) policyBox.getSelectedItem());
        return targeted(chosen != null ? chosen : request.policy());
    }

    /** Sets the quality field (as typing does): a PSNR in dB, or empty for none. */
    void setQuality(String text) {
        onEdt(() -> {
            qualityField.setText(text == null ? "" : text);
            refresh.run();
        });
    }

    /** {@code choice} with the quality field's target, when it takes one (render's rule and message for the value). */
    private PolicyChoice targeted(PolicyChoice choice) {
        if (!choice.takesQuality()) {
            return choice;
        }
        String text = onEdtGet(qualityField::getText).strip();
        if (text.isEmpty()) {
            return choice;
        }
        double quality;
        try {
            quality = Double.parseDouble(text);
        } catch (NumberFormatException e) {
            throw new UsageException("--quality must be a PSNR in (0, 100] dB, got " + text);
        }
        Checks.requireQuality(quality);
        return choice.withQuality(quality);
    }

    private void refuse(UsageException e) {
        model.setMessage("error: " + e.getMessage());
        console.lass("error: " + e.getMessage());
    }

    /** The request for the editor's text now (null when there is nothing to render). */
    private PreviewRequest currentRequest(PolicyChoice policy) {
        return source.apply(request.withPolicy(policy));
    }

    private void requireOwn() {
        PreviewRenderer.requireOwn(renderer);
    }

    /** Waits until the current own jobs ended (at most {@code millis}, 0 forever); true when they did. */
    boolean awaitRender(long millis) throws InterruptedException {
        return renderer == null || renderer.awaitIdle(millis);
    }

    // ---- reference and image --------------------------------------------------------------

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

    /** Writes the image (8-bit PNG with alpha) atomically. */
    private void saveImage(Path target) throws IOException {
        BufferedImage image = model.imageForSaving();
        if (image == null) {
            throw new IOException("nothing rendered yet, no image to save");
        }
        ImageIo.writePng(image, target);
    }
}
