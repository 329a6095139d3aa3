package org.lass.gui;

import static org.lass.gui.SwingSupport.onEdt;

import java.awt.Dimension;

import javax.swing.JComboBox;
import javax.swing.JSlider;

/**
 * What the preview's image area shows: the main render or the comparison of the two, with the
 * compare mode selector and the wipe slider, and the status and legend lines of what is shown. It
 * owns those controls; the window lays them out. Methods may be called from any thread unless noted.
 */
final class CompareControls {
    private final PreviewModel model;
    private final CompareModel compare;
    private final Runnable refresh;
    private final JComboBox<CompareModel.Mode> modeBox = new JComboBox<>(CompareModel.Mode.values());
    private final JSlider wipeSlider = new JSlider(0, 100, 50);
    private volatile boolean comparing;

    /**
     * Swing thread only.
     *
     * @param model the main render
     * @param compare the comparison of the main render with the second
     * @param refresh redraws the window
     */
    CompareControls(PreviewModel model, CompareModel compare, Runnable refresh) {
        this.model = model;
        this.compare = compare;
        this.refresh = refresh;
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
    }

    JComboBox<CompareModel.Mode> modeBox() {
        return modeBox;
    }

    JSlider wipeSlider() {
        return wipeSlider;
    }

    /** Whether the image area shows the comparison (else the main render). */
    boolean comparing() {
        return comparing;
    }

    /** Shows the comparison from now on ({@code true}), or the main render. */
    void setComparing(boolean comparing) {
        this.comparing = comparing;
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

    /** Enables the mode selector and shows the wipe slider for what is shown. Swing thread. */
    void refreshControls() {
        modeBox.setEnabled(comparing);
        wipeSlider.setVisible(comparing && compare.mode() == CompareModel.Mode.WIPE);
    }

    /** The compare mode (as the mode selector does). */
    void setMode(CompareModel.Mode mode) {
        onEdt(() -> {
            modeBox.setSelectedItem(mode);
            compare.setMode(mode);
            refresh.run();
        });
    }
}
