package org.lass.sampling;

import java.lang.reflect.Field;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.sunflow.system.Plugins;
import org.sunflow.util.FastHashMap;

/**
 * The one reflective reader of Sunflow's plugin tables ({@code Plugins.pluginClasses}, which
 * Sunflow keeps private): the names registered, for error messages and help, and the table itself
 * for the loader that replaces one of Sunflow's own plugins.
 */
public final class PluginNames {
    private PluginNames() {
    }

    /** Sorted names; empty if the table's layout is not the one this was written against. */
    public static List<String> of(Plugins<?> plugins) {
        List<String> names = new ArrayList<>();
        try {
            for (FastHashMap.Entry<String, ?> e : table(plugins)) {
                names.add(e.getKey());
            }
        } catch (ReflectiveOperationException | ClassCastException e) {
            return List.of();
        }
        Collections.sort(names);
        return names;
    }

    /**
     * The live table of names to plugin classes of {@code plugins}.
     *
     * @throws ReflectiveOperationException when this Sunflow build has no such field or hides it
     * @throws ClassCastException when the field is not the table this was written against
     */
    @SuppressWarnings("unchecked")
    public static <T> FastHashMap<String, Class<? extends T>> table(Plugins<T> plugins) throws ReflectiveOperationException {
        Field f = Plugins.class.getDeclaredField("pluginClasses");
        f.setAccessible(true);
        return (FastHashMap<String, Class<? extends T>>) f.get(plugins);
    }
}
