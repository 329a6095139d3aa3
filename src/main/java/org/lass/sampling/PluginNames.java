package org.lass.sampling;

import java.lang.reflect.Field;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import org.sunflow.system.Plugins;
import org.sunflow.util.FastHashMap;

/** The names registered in one of Sunflow's plugin tables, for error messages and help. */
public final class PluginNames {
    private PluginNames() {
    }

    /** Sorted names; empty if the table's layout is not the one this was written against. */
    public static List<String> of(Plugins<?> plugins) {
        List<String> names = new ArrayList<>();
        try {
            Field f = Plugins.class.getDeclaredField("pluginClasses");
            f.setAccessible(true);
            FastHashMap<?, ?> map = (FastHashMap<?, ?>) f.get(plugins);
            for (FastHashMap.Entry<?, ?> e : map) {
                names.add(String.valueOf(e.getKey()));
            }
        } catch (ReflectiveOperationException | ClassCastException e) {
            return List.of();
        }
        Collections.sort(names);
        return names;
    }
}
