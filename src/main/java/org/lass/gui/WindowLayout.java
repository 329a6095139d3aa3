package org.lass.gui;

import static org.lass.gui.SwingSupport.button;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.util.ArrayList;
import java.util.List;

import javax.swing.BorderFactory;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JSplitPane;
import javax.swing.JTabbedPane;
import javax.swing.JToolBar;

/**
 * The preview window's widgets and where they sit: the two toolbars (file and render; view and
 * compare), the editor beside the image area over the Console and Inspector tabs, and the legend
 * and status lines below. It keeps the controls only own renders may use, to enable them.
 * {@link PreviewWindow} puts the parts in its frame; Swing thread only.
 */
final class WindowLayout {
    private final JTabbedPane tabs = new JTabbedPane();
    private final JLabel status = new JLabel(" ");
    private final JLabel legend = new JLabel(" ");
    private final List<JComponent> ownRenderOnly = new ArrayList<>();

    /** The toolbars: file, Build, Render, IPR, Cancel, policy and reference; view, zoom, compare. */
    JComponent toolbars(EditorController editor, RenderController render, ViewController view) {
        JToolBar file = new JToolBar();
        file.setFloatable(false);
        file.add(own(button("New", e -> editor.newScene())));
        file.add(own(button("Open...", e -> editor.chooseScene())));
        file.add(own(button("Save", e -> editor.saveScene(false))));
        file.add(own(button("Save As...", e -> editor.saveScene(true))));
        file.addSeparator();
        file.add(own(button("Build", e -> editor.startBuild())));
        file.add(own(button("Render", e -> render.renderCurrent())));
        file.add(own(button("IPR", e -> render.renderIpr())));
        file.add(render.cancelButton());
        file.addSeparator();
        file.add(new JLabel(" Policy: "));
        file.add(own(render.policies().policyBox()));
        file.add(new JLabel(" Quality dB: "));
        file.add(own(render.policies().qualityField()));
        file.addSeparator();
        file.add(render.images().saveImageButton());
        file.add(button("Reference...", e -> render.images().chooseReference()));
        file.add(own(button("Full reference", e -> render.renderReference())));

        JToolBar views = new JToolBar();
        views.setFloatable(false);
        views.add(new JLabel(" View: "));
        views.add(view.viewBox());
        views.addSeparator();
        views.add(button("Fit", e -> view.zoomFit()));
        views.add(button("1:1", e -> view.zoomActual()));
        views.add(button("Zoom +", e -> view.zoomStep(1)));
        views.add(button("Zoom -", e -> view.zoomStep(-1)));
        views.addSeparator();
        views.add(new JLabel(" Compare with: "));
        views.add(own(render.policies().policyBBox()));
        views.add(own(button("Compare", e -> render.compareChosen())));
        views.add(render.shown().modeBox());
        views.add(render.shown().wipeSlider());

        JPanel bars = new JPanel(new BorderLayout());
        bars.add(file, BorderLayout.NORTH);
        bars.add(views, BorderLayout.SOUTH);
        return bars;
    }

    /** The centre: the editor on the left; on the right the image area over the Console and Inspector tabs. */
    JComponent centre(EditorController editor, ViewController view, ConsolePane consolePane) {
        JScrollPane editorScroll = new JScrollPane(editor.area());
        editorScroll.setPreferredSize(new Dimension(330, 400));
        tabs.addTab("Console", consolePane.panel());
        tabs.addTab("Inspector", new JScrollPane(view.inspectorArea()));
        JSplitPane right = new JSplitPane(JSplitPane.VERTICAL_SPLIT, view.imagePanel(), tabs);
        right.setResizeWeight(0.78);
        JSplitPane centre = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, editorScroll, right);
        centre.setResizeWeight(0.3);
        return centre;
    }

    /** The foot: the legend over the status line. */
    JComponent south() {
        legend.setBorder(BorderFactory.createEmptyBorder(2, 6, 2, 6));
        status.setBorder(BorderFactory.createEmptyBorder(2, 6, 4, 6));
        JPanel south = new JPanel(new BorderLayout());
        south.add(legend, BorderLayout.NORTH);
        south.add(status, BorderLayout.SOUTH);
        return south;
    }

    /** Brings the Inspector tab to the front. */
    void selectInspector() {
        tabs.setSelectedIndex(1);
    }

    void showStatus(String text) {
        status.setText(text);
    }

    void showLegend(String text) {
        legend.setText(html(text));
    }

    /** Enables the controls for own renders, or disables them (an attached window). */
    void enableOwnRenders(boolean enabled) {
        for (JComponent c : ownRenderOnly) {
            c.setEnabled(enabled);
        }
    }

    /** A control for own renders only (disabled in an attached window). */
    private JComponent own(JComponent c) {
        ownRenderOnly.add(c);
        return c;
    }

    private static String html(String text) {
        String escaped = text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
        return "<html><body style='width: 900px'>" + escaped + "</body></html>";
    }
}
