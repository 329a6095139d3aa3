package org.lass.scene;

import java.util.List;

import org.lass.sampling.PluginNames;
import org.sunflow.PluginRegistry;
import org.sunflow.core.parser.SCAsciiParser;
import org.sunflow.core.parser.SCBinaryParser;
import org.sunflow.system.Plugins;

/** Registration of the scene parsers the Debian Sunflow build leaves out, and plugin name lists. */
public final class SunflowPlugins {
    private static boolean parsersRegistered;

    private SunflowPlugins() {
    }

    /**
     * Registers the parsers for {@code .sc} (with line tracking), {@code .sca} and {@code .scb}
     * files, and the checked reader of {@code .hdr} images, once; later calls do nothing.
     */
    public static synchronized void ensureParsers() {
        SunflowLog.install();
        if (parsersRegistered) {
            return;
        }
        PluginRegistry.parserPlugins.registerPlugin("sc", LineTrackingScParser.class);
        PluginRegistry.parserPlugins.registerPlugin("sca", SCAsciiParser.class);
        PluginRegistry.parserPlugins.registerPlugin("scb", SCBinaryParser.class);
        replace(PluginRegistry.bitmapReaderPlugins, "hdr", CheckedHdrReader.class);
        parsersRegistered = true;
    }

    /** Puts {@code type} in place of a plugin Sunflow registered itself (registerPlugin would warn about it). */
    private static <T> void replace(Plugins<T> plugins, String name, Class<? extends T> type) {
        try {
            PluginNames.table(plugins).put(name, type);
        } catch (ReflectiveOperationException | RuntimeException e) {
            throw new IllegalStateException("cannot replace Sunflow's " + name + " plugin in this Sunflow build: " + e, e);
        }
    }

    /** Valid image sampler names ({@code bucket}, {@code ipr}, ... and any lass registers). */
    public static List<String> samplerNames() {
        return names(PluginRegistry.imageSamplerPlugins);
    }

    /** Valid pixel filter names. */
    public static List<String> filterNames() {
        return names(PluginRegistry.filterPlugins);
    }

    /** Valid bucket order names. */
    public static List<String> bucketOrderNames() {
        return names(PluginRegistry.bucketOrderPlugins);
    }

    /**
     * The registered names of one Sunflow plugin table, sorted ({@link PluginNames}, the one
     * reflective reader of Sunflow's tables); a build that hides them is an error here.
     */
    public static List<String> names(Plugins<?> plugins) {
        List<String> names = PluginNames.of(plugins);
        if (names.isEmpty()) {
            throw new IllegalStateException("this Sunflow build hides its plugin names"
                    + " (Plugins.pluginClasses not readable)");
        }
        return names;
    }
}
