package org.lass.gui;

import static org.lass.gui.SwingSupport.onEdt;
import static org.lass.gui.SwingSupport.onEdtGet;

import java.awt.Component;
import java.io.IOException;
import java.nio.file.Path;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Consumer;

import javax.swing.JFileChooser;
import javax.swing.JOptionPane;
import javax.swing.JTextArea;
import javax.swing.SwingUtilities;
import javax.swing.filechooser.FileNameExtensionFilter;

import org.lass.scene.SceneException;

/**
 * The preview window's scene editor controller: New, Open, Save, Save As and Build on the
 * {@link SceneEditor}'s text, the line a build or render failed at, and what Render renders (the
 * editor's text, or a file the editor cannot hold). Builds run on the window's
 * {@link PreviewRenderer}, never beside a render. Methods without a note run on the Swing thread;
 * those that say "any thread" are what {@link WindowDriver} calls.
 */
final class EditorController {
    private final SceneEditor sceneEditor;
    private final boolean editable;
    private final PreviewRenderer renderer;
    private final PreviewModel model;
    private final ConsoleModel console;
    private final Component parent;
    private final Consumer<Path> sceneFileChanged;
    private final Runnable renderNow;
    private final Runnable edited;
    private final Runnable refresh;
    private boolean renderFileItself;
    private String shownFailure;

    /**
     * @param editable false for a window attached to a render driven elsewhere (read-only, no builds)
     * @param renderer the window's own renderer, or null when attached
     * @param model the render whose messages and failures the editor reports
     * @param parent the dialogs' parent
     * @param sceneFileChanged told of the scene file renders should name from now on
     * @param renderNow renders the editor's text (after Open)
     * @param edited runs after each edit and save (the title follows the document)
     * @param refresh redraws the window
     */
    EditorController(boolean editable, PreviewRenderer renderer, PreviewModel model, ConsoleModel console,
            Component parent, Consumer<Path> sceneFileChanged, Runnable renderNow, Runnable edited, Runnable refresh) {
        this.editable = editable;
        this.renderer = renderer;
        this.model = model;
        this.console = console;
        this.parent = parent;
        this.sceneFileChanged = sceneFileChanged;
        this.renderNow = renderNow;
        this.edited = edited;
        this.refresh = refresh;
        this.sceneEditor = new SceneEditor(editable, edited);
    }

    JTextArea area() {
        return sceneEditor.area();
    }

    SceneDocument document() {
        return sceneEditor.document();
    }

    // ---- what Render renders --------------------------------------------------------------

    /**
     * {@code base} on the editor's text now, or on its scene file when the editor does not hold
     * the scene; null when there is nothing to render. Any thread.
     */
    PreviewRequest source(PreviewRequest base) {
        return onEdtGet(() -> {
            SceneDocument document = sceneEditor.document();
            if (editable && !renderFileItself && (!document.text().isBlank() || document.file() != null)) {
                return base.withSource(document.snapshot());
            }
            return base.scene() != null ? base : null;
        });
    }

    /** Highlights the line of a failed render's reason, once per failure; null: no failure. */
    void showRenderFailure(String failure) {
        if (failure != null && !failure.equals(shownFailure)) {
            sceneEditor.highlightLine(SceneText.lineOf(failure, sceneEditor.document().text()));
        }
        shownFailure = failure;
    }

    // ---- text (any thread) ----------------------------------------------------------------

    String editorText() {
        return onEdtGet(sceneEditor::text);
    }

    /** Replaces the editor's text (as typing would). */
    void setEditorText(String text) {
        onEdt(() -> sceneEditor.setText(text));
    }

    /** The editor line highlighted as an error (1-based), or 0. */
    int highlightedLine() {
        return onEdtGet(sceneEditor::highlightedLine);
    }

    // ---- files ----------------------------------------------------------------------------

    /** Opens {@code file} into the editor (as Open does, without rendering). Any thread. */
    void loadEditor(Path file) {
        onEdt(() -> {
            try {
                setDocument(SceneDocument.open(file));
            } catch (IOException e) {
                // Binary or Sunflow-ASCII (.scb, .sca), or unreadable for the editor: render the file itself.
                setDocument(SceneDocument.untitled());
                sceneFileChanged.accept(file);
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
            sceneFileChanged.accept(next.file());
        }
        refresh.run();
    }

    /** Saves the editor's text to {@code target} atomically (as Save As does). Any thread. */
    void saveSceneAs(Path target) throws IOException {
        IOException failure = onEdtGet(() -> {
            try {
                sceneEditor.document().saveAs(target);
                sceneFileChanged.accept(target);
                console.lass("saved " + target);
                edited.run();
                return null;
            } catch (IOException e) {
                return e;
            }
        });
        if (failure != null) {
            throw failure;
        }
    }

    /** Asks before unsaved changes are lost; true when there are none or the user agrees. */
    boolean confirmDiscard(String what) {
        SceneDocument document = sceneEditor.document();
        if (!editable || !document.isDirty() || !parent.isShowing()) {
            return true;
        }
        int answer = JOptionPane.showConfirmDialog(parent, document.title() + " has unsaved changes. Discard them and "
                + what + "?", "lass preview", JOptionPane.OK_CANCEL_OPTION, JOptionPane.WARNING_MESSAGE);
        return answer == JOptionPane.OK_OPTION;
    }

    /** New: an empty untitled scene. */
    void newScene() {
        if (confirmDiscard("start a new scene")) {
            setDocument(SceneDocument.untitled());
        }
    }

    /** Open...: a scene chosen in a dialog, rendered at once. */
    void chooseScene() {
        if (!confirmDiscard("open another scene")) {
            return;
        }
        Path current = sceneEditor.document().file();
        JFileChooser chooser = new JFileChooser(current != null
                ? current.toAbsolutePath().getParent().toFile() : new java.io.File("."));
        chooser.setFileFilter(new FileNameExtensionFilter("Sunflow scenes (.sc, .java)", "sc", "java"));
        if (chooser.showOpenDialog(parent) == JFileChooser.APPROVE_OPTION) {
            Path scene = chooser.getSelectedFile().toPath();
            try {
                setDocument(SceneDocument.open(scene));
                renderNow.run();
            } catch (IOException e) {
                model.setMessage("error: " + e.getMessage());
                console.lass("error: " + e.getMessage());
            }
        }
    }

    /** Save (or Save As... with {@code choose}, or for an untitled scene). */
    void saveScene(boolean choose) {
        Path target = sceneEditor.document().file();
        if (choose || target == null) {
            JFileChooser chooser = new JFileChooser(target != null ? target.toAbsolutePath().getParent().toFile()
                    : new java.io.File("."));
            chooser.setFileFilter(new FileNameExtensionFilter("Sunflow scenes (.sc, .java)", "sc", "java"));
            if (chooser.showSaveDialog(parent) != JFileChooser.APPROVE_OPTION) {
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

    // ---- build ----------------------------------------------------------------------------

    /**
     * Builds the editor's text (as Build does) and waits for it: null when the scene built, else
     * the one-line problem, which the console shows and whose line the editor highlights. A
     * failed build leaves the image as it was. Any thread but Swing's.
     */
    String build() throws InterruptedException {
        CompletableFuture<String> result = startBuild();
        try {
            return result.get();
        } catch (java.util.concurrent.ExecutionException e) {
            throw new IllegalStateException(e.getCause());
        }
    }

    /** Build: starts the build and returns; the console and the editor show how it ended. */
    CompletableFuture<String> startBuild() {
        PreviewRenderer.requireOwn(renderer);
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
}
