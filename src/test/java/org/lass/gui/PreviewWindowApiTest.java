package org.lass.gui;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.lang.reflect.Method;
import java.lang.reflect.Modifier;
import java.util.Arrays;
import java.util.Set;
import java.util.TreeSet;
import java.util.stream.Collectors;

import org.junit.jupiter.api.Test;

/**
 * The window's public methods are what its real callers use ({@code lass preview}, {@code lass
 * render --preview}); what a program does as a user would goes through {@link PreviewDriver}, so
 * test hooks do not grow back on the window. Headless: reads the classes only.
 */
class PreviewWindowApiTest {
    private static Set<String> publicMethods(Class<?> type) {
        return Arrays.stream(type.getDeclaredMethods()).filter(m -> Modifier.isPublic(m.getModifiers()))
                .map(Method::getName).collect(Collectors.toCollection(TreeSet::new));
    }

    @Test
    void theWindowOffersOpeningAttachingClosingAndItsDriver() {
        assertEquals(new TreeSet<>(Set.of("requireDisplay", "open", "attach", "driver", "display", "renderFinished",
                "renderFailed", "close", "awaitClosed")), publicMethods(PreviewWindow.class));
        assertEquals(0, PreviewWindow.class.getInterfaces().length, "the window is not a driver itself");
    }
}
