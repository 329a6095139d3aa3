package org.lass.gui;

import java.awt.Color;
import java.awt.Font;

import javax.swing.JTextArea;
import javax.swing.event.DocumentEvent;
import javax.swing.event.DocumentListener;
import javax.swing.text.BadLocationException;
import javax.swing.text.DefaultHighlighter;
import javax.swing.text.Highlighter;

/**
 * The preview window's scene editor: the text area, the {@link SceneDocument} it edits and the
 * highlight of a line a build or render failed at. Swing thread only; the window owns the file
 * dialogs, the build and the render, and hears of each edit through {@code edited}.
 */
final class SceneEditor {
    /** Packed RGB of the error line's highlight (no AWT object in a static field: see PreviewWindow.requireDisplay). */
    private static final int ERROR_LINE = 0xffc0c0;

    private final JTextArea area;
    private final boolean editable;
    private final Runnable edited;
    private SceneDocument document = SceneDocument.untitled();
    private boolean loading;
    private Object errorHighlight;

    /** An editor, read-only unless {@code editable}; {@code edited} runs after each change the user makes. */
    SceneEditor(boolean editable, Runnable edited) {
        this.editable = editable;
        this.edited = edited;
        area = new JTextArea(document.text());
        area.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 12));
        area.setTabSize(4);
        area.setEditable(editable);
        area.getDocument().addDocumentListener(new DocumentListener() {
            @Override
            public void insertUpdate(DocumentEvent e) {
                changed();
            }

            @Override
            public void removeUpdate(DocumentEvent e) {
                changed();
            }

            @Override
            public void changedUpdate(DocumentEvent e) {
                changed();
            }
        });
    }

    JTextArea area() {
        return area;
    }

    SceneDocument document() {
        return document;
    }

    String text() {
        return area.getText();
    }

    /** Replaces the text as typing would (the document follows). */
    void setText(String text) {
        area.setText(text);
        area.setCaretPosition(0);
    }

    /** Shows {@code next}'s text; the change is not an edit. */
    void show(SceneDocument next) {
        document = next;
        loading = true;
        try {
            area.setEditable(editable);
            area.setText(next.text());
            area.setCaretPosition(0);
        } finally {
            loading = false;
        }
        clearErrorLine();
    }

    /** Shows a read-only note instead of a scene (a file the editor cannot hold). */
    void showNote(String note) {
        loading = true;
        try {
            area.setEditable(false);
            area.setText(note);
        } finally {
            loading = false;
        }
    }

    private void changed() {
        if (loading) {
            return;
        }
        document.setText(area.getText());
        clearErrorLine();
        edited.run();
    }

    /** The line highlighted as an error (1-based), or 0. */
    int highlightedLine() {
        if (errorHighlight == null) {
            return 0;
        }
        try {
            return area.getLineOfOffset(((Highlighter.Highlight) errorHighlight).getStartOffset()) + 1;
        } catch (BadLocationException e) {
            return 0;
        }
    }

    /** Highlights {@code line} (1-based) and moves the caret there; 0 or a line past the end clears it. */
    void highlightLine(int line) {
        clearErrorLine();
        if (line <= 0 || line > area.getLineCount()) {
            return;
        }
        try {
            int start = area.getLineStartOffset(line - 1);
            int end = area.getLineEndOffset(line - 1);
            errorHighlight = area.getHighlighter().addHighlight(start, Math.max(start + 1, end),
                    new DefaultHighlighter.DefaultHighlightPainter(new Color(ERROR_LINE)));
            area.setCaretPosition(start);
        } catch (BadLocationException e) {
            errorHighlight = null;
        }
    }

    void clearErrorLine() {
        if (errorHighlight != null) {
            area.getHighlighter().removeHighlight(errorHighlight);
            errorHighlight = null;
        }
    }
}
