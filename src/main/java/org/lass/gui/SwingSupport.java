package org.lass.gui;

import java.awt.event.ActionEvent;
import java.awt.event.ActionListener;
import java.lang.reflect.InvocationTargetException;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.Supplier;

import javax.swing.AbstractAction;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;

/** What the preview window's parts share to reach Swing: running on its thread, buttons, key bindings. */
final class SwingSupport {
    private SwingSupport() {
    }

    /** Runs {@code action} on the Swing thread and waits for it (at once when already there). */
    static void onEdt(Runnable action) {
        if (SwingUtilities.isEventDispatchThread()) {
            action.run();
            return;
        }
        try {
            SwingUtilities.invokeAndWait(action);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while waiting for the window", e);
        } catch (InvocationTargetException e) {
            Throwable cause = e.getCause();
            if (cause instanceof RuntimeException runtime) {
                throw runtime;
            }
            throw new IllegalStateException("the window failed: " + cause, cause);
        }
    }

    /** What {@code read} returns on the Swing thread. */
    static <T> T onEdtGet(Supplier<T> read) {
        AtomicReference<T> value = new AtomicReference<>();
        onEdt(() -> value.set(read.get()));
        return value.get();
    }

    /** A toolbar button that does not take the focus (the image area keeps its keys). */
    static JButton button(String text, ActionListener action) {
        JButton b = new JButton(text);
        b.setFocusable(false);
        b.addActionListener(action);
        return b;
    }

    /** Binds {@code keys} on {@code c} (in the input map {@code when}) to {@code action}. */
    static void bind(JComponent c, int when, String name, Runnable action, KeyStroke... keys) {
        for (KeyStroke k : keys) {
            c.getInputMap(when).put(k, name);
        }
        c.getActionMap().put(name, new AbstractAction() {
            private static final long serialVersionUID = 1L;

            @Override
            public void actionPerformed(ActionEvent e) {
                action.run();
            }
        });
    }
}
