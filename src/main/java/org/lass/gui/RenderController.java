package org.lass.gui;

import static org.lass.gui.SwingSupport.button;

import java.awt.Component;
import java.nio.file.Path;
import java.util.List;
import java.util.Objects;
import java.util.function.UnaryOperator;

import javax.swing.JButton;

import org.lass.render.UsageException;
import org.lass.sampling.Policies;
import org.lass.sampling.RenderSession;
import org.lass.scene.RenderStats;
import org.sunflow.core.Display;

/**
 * The preview window's render controller: starts Render, IPR, Compare and Full reference through
 * the window's {@link PreviewRenderer} (or takes the end of a render driven elsewhere, for an
 * attached window) and Cancel. The policies come from its {@link PolicyControls}, what is shown
 * (one render or the comparison) is its {@link CompareControls}, the reference and Save image its
 * {@link ImageFiles}; the window lays their controls out. Methods may be called from any thread.
 */
final class RenderController {
    private final PreviewModel model;
    private final PreviewModel modelB;
    private final ConsoleModel console;
    private final PreviewRenderer renderer;
    private final Display display;
    private final RenderSession attachedSession;
    private final UnaryOperator<PreviewRequest> source;
    private final PolicyControls policies;
    private final CompareControls shown;
    private final ImageFiles images;
    private final JButton cancelButton;
    private volatile PreviewRequest request;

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
        this.console = console;
        this.renderer = renderer;
        this.display = display;
        this.attachedSession = attachedSession;
        this.request = request;
        this.source = source;
        cancelButton = button("Cancel", e -> cancel());
        images = new ImageFiles(model, compare, console, parent);
        shown = new CompareControls(model, compare, refresh);
        policies = new PolicyControls(request, this::refreshControls, refresh);
    }

    // ---- the parts and controls, for the window ---------------------------------------------

    /** The policy boxes and the quality field. */
    PolicyControls policies() {
        return policies;
    }

    /** What is shown: one render or the comparison, its mode and wipe, its status and legend lines. */
    CompareControls shown() {
        return shown;
    }

    /** Reference... and Save image... */
    ImageFiles images() {
        return images;
    }

    JButton cancelButton() {
        return cancelButton;
    }

    /** Enables the controls for the state of the renders. Swing thread. */
    void refreshControls() {
        boolean busy = model.state().busy() || modelB.state().busy();
        cancelButton.setEnabled(busy);
        images.refreshControls();
        shown.refreshControls();
        if (renderer != null) {
            policies.refreshControls();
        }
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
        shown.setComparing(false);
        model.views().shareRange(Double.NaN, Double.NaN);
        renderer.start(next);
    }

    /** Renders the editor's text with the chosen policy (as Render does). */
    void renderCurrent() {
        requireOwn();
        PreviewChoice chosen;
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
        PreviewRequest next = currentRequest(PreviewChoice.ipr());
        if (next != null) {
            render(next);
        }
    }

    /** Compare: the policy against the one chosen in Compare with. */
    void compareChosen() {
        PreviewChoice b = policies.chosenB();
        if (b != null) {
            try {
                compare(policy(), policies.targeted(b));
            } catch (UsageException e) {
                refuse(e);
            }
        }
    }

    /**
     * Renders the editor's text with policy {@code a} into the main model and then with {@code b}
     * into the second, one after the other, and shows them compared.
     */
    void compare(PreviewChoice a, PreviewChoice b) {
        requireOwn();
        PreviewRequest first = currentRequest(a);
        if (first == null) {
            model.setMessage("nothing to compare: write a scene or open one");
            return;
        }
        request = first;
        shown.setComparing(true);
        renderer.startAll(List.of(new PreviewRenderer.Step(first, model),
                new PreviewRenderer.Step(first.withPolicy(b), modelB)));
    }

    /**
     * Renders the editor's scene with the full policy (Sunflow's aa max everywhere) and makes it
     * the reference of both renders: PSNR in the status line and the error view.
     */
    void renderReference() {
        requireOwn();
        PreviewRequest full = currentRequest(PreviewChoice.builtIn(Policies.FULL));
        if (full == null) {
            model.setMessage("nothing to render: write a scene or open one");
            return;
        }
        PreviewModel scratch = new PreviewModel();
        renderer.startAll(List.of(new PreviewRenderer.Step(full, scratch)));
        renderer.submit(() -> {
            if (scratch.state() == PreviewModel.RenderState.DONE) {
                images.setReference(scratch.linearImage(), "the full render");
            } else {
                console.lass("the reference render ended " + scratch.statusText());
            }
        });
    }

    /**
     * The policy chosen in the policy box (Render's), with the quality field's target when it takes one.
     *
     * @throws UsageException for a bad target, with render's message
     */
    PreviewChoice policy() {
        return policies.policy(() -> request.policy());
    }

    private void refuse(UsageException e) {
        model.setMessage("error: " + e.getMessage());
        console.lass("error: " + e.getMessage());
    }

    /** The request for the editor's text now (null when there is nothing to render). */
    private PreviewRequest currentRequest(PreviewChoice policy) {
        return source.apply(request.withPolicy(policy));
    }

    private void requireOwn() {
        PreviewRenderer.requireOwn(renderer);
    }

    /** Waits until the current own jobs ended (at most {@code millis}, 0 forever); true when they did. */
    boolean awaitRender(long millis) throws InterruptedException {
        return renderer == null || renderer.awaitIdle(millis);
    }
}
