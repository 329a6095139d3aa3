package org.lass.gui;

import java.awt.Rectangle;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;

/**
 * What a program may do with a preview window from outside, as a user would with the mouse and
 * keyboard: the screenshot tool and the real-window tests drive a window through this
 * ({@link PreviewWindow#driver()}) and nothing else. Every method may be called from any thread.
 * A render driven elsewhere is fed through {@link PreviewWindow} itself (its display, its end),
 * as {@code lass render --preview} does.
 */
public interface PreviewDriver {
    // ---- what the window shows (read only; the models are the window's own) ---------------

    /** The model the window draws (policy A). */
    PreviewModel model();

    /** The second render of a comparison. */
    PreviewModel modelB();

    /** The comparison of the two renders. */
    CompareModel compare();

    /** The window's console. */
    ConsoleModel console();

    // ---- the editor -----------------------------------------------------------------------

    /** The editor's text. */
    String editorText();

    /** Replaces the editor's text (as typing would). */
    void setEditorText(String text);

    /** Opens {@code file} into the editor (as Open does, without rendering). */
    void loadEditor(Path file);

    /** Saves the editor's text to {@code target} atomically (as Save As does). */
    void saveSceneAs(Path target) throws IOException;

    /** Builds the editor's scene (as Build does) and waits; returns the error, or null. */
    String build() throws InterruptedException;

    /** The editor line highlighted as an error (1-based), or 0. */
    int highlightedLine();

    // ---- renders and the comparison -------------------------------------------------------

    /** Renders the editor's text with the chosen policy (as Render does). */
    void renderCurrent();

    /** Renders the editor's text with policies {@code a} and {@code b} one after the other (as Compare does). */
    void compare(PreviewChoice a, PreviewChoice b);

    /** The compare mode (as the mode selector does). */
    void setCompareMode(CompareModel.Mode mode);

    /** The policy chosen in the policy box (Render's). */
    PreviewChoice policy();

    /** Waits until the current own jobs ended (at most {@code millis}, 0 forever); true when they did. */
    boolean awaitRender(long millis) throws InterruptedException;

    // ---- the view -------------------------------------------------------------------------

    /** Switches the view (as the view selector does). */
    void setView(PreviewViews.ViewKind view);

    /** Fits the image into the image area (as Fit does). */
    void zoomFit();

    /** One image pixel per screen pixel (as 1:1 does). */
    void zoomActual();

    /** A copy of the zoom as painted now. */
    ZoomState zoomState();

    /** The picture the image area shows now (view or comparison), unscaled. */
    BufferedImage shownPicture();

    /** Inspects pixel ({@code x}, {@code y}) of {@code target} (as a click does) and waits for the report. */
    PixelInspector.PixelReport inspectAndWait(PreviewModel target, int x, int y) throws InterruptedException;

    // ---- the window on screen -------------------------------------------------------------

    /** The image area's rectangle on screen (the whole viewport of the zoom). */
    Rectangle imageAreaOnScreen();

    /** The screen rectangle where the picture is drawn (the part of the image area it covers). */
    Rectangle viewAreaOnScreen();

    /** The window's rectangle on screen. */
    Rectangle windowOnScreen();

    /** Resizes the window (the image area grows with it). */
    void setWindowSize(int width, int height);

    /** Closes the window (as its close button does, without asking about unsaved changes). */
    void close();

    /** Waits at most {@code millis} for the window to close; true when it did. */
    boolean awaitClosed(long millis) throws InterruptedException;
}
