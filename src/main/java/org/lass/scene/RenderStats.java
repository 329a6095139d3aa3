package org.lass.scene;

import java.lang.reflect.Field;

import org.sunflow.SunflowAPI;
import org.sunflow.core.Scene;
import org.sunflow.core.Statistics;

/**
 * What one render cost: wall time and Sunflow's ray counters. Sunflow keeps its counters
 * private ({@code SunflowAPI.scene} → {@code Scene.stats} → {@code Statistics}); {@link #read}
 * is the one place that reaches them, by reflection.
 *
 * @param settings the settings the image was rendered with
 * @param wallTimeNanos wall-clock time of the render call
 * @param eyeRays primary (camera) rays, one per image sample
 * @param shadowRays shadow rays
 * @param reflectionRays reflection rays
 * @param glossyRays glossy rays
 * @param refractionRays refraction rays
 * @param totalRays all rays traced
 */
public record RenderStats(SceneSettings settings, long wallTimeNanos, long eyeRays, long shadowRays,
        long reflectionRays, long glossyRays, long refractionRays, long totalRays) {

    /** Image pixels. */
    public long pixels() {
        return (long) settings.width() * settings.height();
    }

    /** Primary samples (eye rays) per pixel. */
    public double primarySamplesPerPixel() {
        return pixels() == 0 ? 0 : (double) eyeRays / pixels();
    }

    /** Wall time in seconds. */
    public double wallTimeSeconds() {
        return wallTimeNanos / 1e9;
    }

    /** Reads the counters of the last render of {@code api}. */
    public static RenderStats read(SunflowAPI api, SceneSettings settings, long wallTimeNanos) {
        try {
            Scene scene = (Scene) field(SunflowAPI.class, "scene").get(api);
            Statistics stats = (Statistics) field(Scene.class, "stats").get(scene);
            return new RenderStats(settings, wallTimeNanos,
                    counter(stats, "numEyeRays"), counter(stats, "numShadowRays"),
                    counter(stats, "numReflectionRays"), counter(stats, "numGlossyRays"),
                    counter(stats, "numRefractionRays"), counter(stats, "numRays"));
        } catch (ReflectiveOperationException | RuntimeException e) {
            throw new IllegalStateException("cannot read Sunflow's render statistics"
                    + " (SunflowAPI.scene / Scene.stats / Statistics counters not found in this build): " + e, e);
        }
    }

    private static long counter(Statistics stats, String name) throws ReflectiveOperationException {
        return field(Statistics.class, name).getLong(stats);
    }

    private static Field field(Class<?> owner, String name) throws NoSuchFieldException {
        Field field = owner.getDeclaredField(name);
        field.setAccessible(true);
        return field;
    }
}
