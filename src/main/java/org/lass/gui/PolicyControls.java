package org.lass.gui;

import static org.lass.gui.SwingSupport.onEdt;
import static org.lass.gui.SwingSupport.onEdtGet;

import java.awt.Component;
import java.awt.Dimension;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;

import javax.swing.DefaultComboBoxModel;
import javax.swing.DefaultListCellRenderer;
import javax.swing.JComboBox;
import javax.swing.JList;
import javax.swing.JTextField;

import org.lass.render.Checks;
import org.lass.render.UsageException;
import org.lass.sampling.Policies;

/**
 * Which policies the preview's renders use: the policy box (Render's), the Compare with box and
 * the quality field, and the policy they name with the field's target (render's rule and message
 * for the value). It owns those controls; the window lays them out. Methods may be called from any
 * thread unless noted.
 */
final class PolicyControls {
    private final JComboBox<PreviewChoice> policyBox = new JComboBox<>();
    private final JComboBox<PreviewChoice> policyBBox = new JComboBox<>();
    private final JTextField qualityField = new JTextField(5);
    private final Runnable refresh;

    /**
     * Swing thread only.
     *
     * @param request the settings renders start from (its policy is offered first), or null when attached
     * @param chosen called when the policy box's choice changed
     * @param refresh redraws the window
     */
    PolicyControls(PreviewRequest request, Runnable chosen, Runnable refresh) {
        this.refresh = refresh;
        policyBox.setPrototypeDisplayValue(PreviewChoice.defaults());
        policyBox.setPreferredSize(new Dimension(250, 26));
        policyBox.setMaximumSize(new Dimension(250, 30));
        policyBBox.setPreferredSize(new Dimension(250, 26));
        policyBBox.setMaximumSize(new Dimension(250, 30));
        qualityField.setMaximumSize(new Dimension(70, 30));
        qualityField.setToolTipText("Render to this PSNR (dB, in (0, 100]) against full depth, as render --quality:"
                + " --learn learns to it, a model matches its cutoff to it. Empty: off.");
        Double asked = request == null ? null : request.policy().policy().quality();
        qualityField.setText(asked == null ? "" : String.valueOf(asked));
        offerPolicies(request == null ? List.of() : choicesAround(request.policy().withQuality(null)));
        policyBox.addActionListener(e -> chosen.run());
    }

    /** The policies offered: the one asked for first, then the built-in ones. */
    private static List<PreviewChoice> choicesAround(PreviewChoice asked) {
        List<PreviewChoice> list = new ArrayList<>();
        list.add(asked);
        for (PreviewChoice c : List.of(PreviewChoice.builtIn(Policies.CONTRAST), PreviewChoice.builtIn(Policies.FULL),
                PreviewChoice.builtIn(Policies.ORACLE), PreviewChoice.learn(), PreviewChoice.ipr())) {
            if (!list.contains(c)) {
                list.add(c);
            }
        }
        return list;
    }

    /** Fills the policy boxes (B without ipr) and picks B: learn, or contrast when A is learn. */
    private void offerPolicies(List<PreviewChoice> policies) {
        DefaultComboBoxModel<PreviewChoice> a = (DefaultComboBoxModel<PreviewChoice>) policyBox.getModel();
        DefaultComboBoxModel<PreviewChoice> b = (DefaultComboBoxModel<PreviewChoice>) policyBBox.getModel();
        for (PreviewChoice c : policies) {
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
                        value instanceof PreviewChoice p ? p.describe() : value, index, selected, focus);
            }
        });
        policyBBox.setRenderer(policyBox.getRenderer());
        boolean learnFirst = b.getSize() > 0 && b.getElementAt(0).isLearn();
        for (int i = 0; i < b.getSize(); i++) {
            PreviewChoice c = b.getElementAt(i);
            if (learnFirst ? c.is(Policies.CONTRAST) : c.equals(PreviewChoice.learn())) {
                policyBBox.setSelectedIndex(i);
                break;
            }
        }
    }

    JComboBox<PreviewChoice> policyBox() {
        return policyBox;
    }

    JComboBox<PreviewChoice> policyBBox() {
        return policyBBox;
    }

    /** The quality target in dB for the policies that take one ({@code --learn}, a model); empty: off. */
    JTextField qualityField() {
        return qualityField;
    }

    /** Enables the quality field for the policy chosen. Swing thread. */
    void refreshControls() {
        PreviewChoice chosen = (PreviewChoice) policyBox.getSelectedItem();
        qualityField.setEnabled(chosen != null && chosen.takesQuality());
    }

    /**
     * The policy chosen in the policy box (or {@code fallback}'s when none is), with the quality
     * field's target when it takes one.
     *
     * @throws UsageException for a bad target, with render's message
     */
    PreviewChoice policy(Supplier<PreviewChoice> fallback) {
        PreviewChoice chosen = onEdtGet(() -> (PreviewChoice) policyBox.getSelectedItem());
        return targeted(chosen != null ? chosen : fallback.get());
    }

    /** The policy chosen in Compare with, without the quality field's target; null when none is. */
    PreviewChoice chosenB() {
        return onEdtGet(() -> (PreviewChoice) policyBBox.getSelectedItem());
    }

    /** Sets the quality field (as typing does): a PSNR in dB, or empty for none. */
    void setQuality(String text) {
        onEdt(() -> {
            qualityField.setText(text == null ? "" : text);
            refresh.run();
        });
    }

    /**
     * {@code choice} with the quality field's target, when it takes one (render's rule and message for the value).
     *
     * @throws UsageException for a bad target
     */
    PreviewChoice targeted(PreviewChoice choice) {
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
}
