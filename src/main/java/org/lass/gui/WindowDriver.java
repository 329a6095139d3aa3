package org.lass.gui;

import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;

/** {@link PreviewDriver} on a {@link PreviewWindow}: each call goes to the controller whose button it stands for. */
final class WindowDriver implements PreviewDriver {
    private final PreviewWindow window;
    private final CompareModel compare;
    private final ConsoleModel console;
    private final EditorController editor;
    private final RenderController render;
    private final ViewController view;

    WindowDriver(PreviewWindow window, CompareModel compare, ConsoleModel console, EditorController editor,
            RenderController render, ViewController view) {
        this.window = window;
        this.compare = compare;
        this.console = console;
        this.editor = editor;
        this.render = render;
        this.view = view;
    }

    @Override
    public PreviewModel model() {
        return compare.a();
    }

    @Override
    public PreviewModel modelB() {
        return compare.b();
    }

    @Override
    public CompareModel compare() {
        return compare;
    }

    @Override
    public ConsoleModel console() {
        return console;
    }

    @Override
    public String editorText() {
        return editor.editorText();
    }

    @Override
    public void setEditorText(String text) {
        editor.setEditorText(text);
    }

    @Override
    public void loadEditor(Path file) {
        editor.loadEditor(file);
    }

    @Override
    public void saveSceneAs(Path target) throws IOException {
        editor.saveSceneAs(target);
    }

    @Override
    public String build() throws InterruptedException {
        return editor.build();
    }

    @Override
    public int highlightedLine() {
        return editor.highlightedLine();
    }

    @Override
    public void renderCurrent() {
        render.renderCurrent();
    }

    @Override
    public void compare(PreviewChoice a, PreviewChoice b) {
        render.compare(a, b);
    }

    @Override
    public void setCompareMode(CompareModel.Mode mode) {
        render.shown().setMode(mode);
    }

    @Override
    public PreviewChoice policy() {
        return render.policy();
    }

    @Override
    public boolean awaitRender(long millis) throws InterruptedException {
        return render.awaitRender(millis);
    }

    @Override
    public void setView(PreviewViews.ViewKind next) {
        view.setView(next);
    }

    @Override
    public void zoomFit() {
        view.zoomFit();
    }

    @Override
    public void zoomActual() {
        view.zoomActual();
    }

    @Override
    public ZoomState zoomState() {
        return view.zoomState();
    }

    @Override
    public BufferedImage shownPicture() {
        return view.shownPicture();
    }

    @Override
    public PixelInspector.PixelReport inspectAndWait(PreviewModel target, int x, int y) throws InterruptedException {
        return view.inspectAndWait(target, x, y);
    }

    @Override
    public Rectangle imageAreaOnScreen() {
        return view.imageAreaOnScreen();
    }

    @Override
    public Rectangle viewAreaOnScreen() {
        return view.viewAreaOnScreen();
    }

    @Override
    public Rectangle windowOnScreen() {
        return window.onScreen();
    }

    @Override
    public void setWindowSize(int width, int height) {
        window.resize(width, height);
    }

    @Override
    public void close() {
        window.close();
    }

    @Override
    public boolean awaitClosed(long millis) throws InterruptedException {
        return window.awaitClosed(millis);
    }
}
