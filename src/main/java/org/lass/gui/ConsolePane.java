package org.lass.gui;

import static org.lass.gui.SwingSupport.button;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.Font;
import java.io.PrintStream;

import javax.swing.JComboBox;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JScrollPane;
import javax.swing.JTextArea;
import javax.swing.JToolBar;
import javax.swing.text.BadLocationException;

import org.lass.scene.SunflowLog;

/**
 * The preview window's console tab: the {@link ConsoleModel}'s lines (Sunflow's log, while the
 * window is open, and lass's messages), the verbosity of Sunflow's log, and Clear. Swing thread.
 */
final class ConsolePane {
    private final ConsoleModel console;
    private final JTextArea area = new JTextArea(6, 60);
    private final JPanel panel = new JPanel(new BorderLayout());
    private long shownVersion = -1;
    private PrintStream consoleStream;
    private PrintStream previousLogStream;

    ConsolePane(ConsoleModel console) {
        this.console = console;
        area.setEditable(false);
        area.setLineWrap(true);
        area.setFont(new Font(Font.MONOSPACED, Font.PLAIN, 11));
        JToolBar bar = new JToolBar();
        bar.setFloatable(false);
        bar.add(new JLabel("Verbosity: "));
        JComboBox<Integer> verbosityBox = new JComboBox<>(new Integer[] {0, 1, 2, 3, 4});
        verbosityBox.setSelectedItem(SunflowLog.install().verbosity());
        verbosityBox.setMaximumSize(new Dimension(60, 30));
        verbosityBox.setToolTipText("0 none, 1 errors, 2 warnings, 3 information, 4 details");
        verbosityBox.addActionListener(e -> SunflowLog.install().verbosity((Integer) verbosityBox.getSelectedItem()));
        bar.add(verbosityBox);
        bar.add(button("Clear", e -> console.clear()));
        panel.add(bar, BorderLayout.NORTH);
        panel.add(new JScrollPane(area), BorderLayout.CENTER);
    }

    JPanel panel() {
        return panel;
    }

    /** Sunflow's log into the console (and still to standard error), until {@link #uninstall()}. */
    void install() {
        SunflowLog log = SunflowLog.install();
        previousLogStream = log.stream();
        consoleStream = console.stream(previousLogStream);
        log.stream(consoleStream);
    }

    /** Gives Sunflow's log its stream back, unless another window took it since. */
    void uninstall() {
        SunflowLog log = SunflowLog.install();
        if (consoleStream != null && log.stream() == consoleStream) {
            log.stream(previousLogStream);
        }
    }

    /** Shows the lines when they changed, scrolled to the last. */
    void refresh() {
        long version = console.version();
        if (version == shownVersion) {
            return;
        }
        shownVersion = version;
        area.setText(console.text());
        try {
            int last = Math.max(0, area.getLineCount() - 1);
            area.setCaretPosition(area.getLineStartOffset(last));
        } catch (BadLocationException e) {
            area.setCaretPosition(0);
        }
    }
}
