package org.lass.testkit;

import org.lass.sampling.LassSampler;
import org.lass.sampling.RenderSession;
import org.lass.scene.CapturingDisplay;
import org.lass.scene.LoadedScene;
import org.lass.scene.RenderOptions;
import org.lass.scene.Renderer;

/**
 * A loaded scene rendered in this JVM by lass's sampler with a given {@link RenderSession}, its
 * pixels captured: the one copy of what the sampler tests and the hard-scene tests do to render
 * through a session (no command line in between).
 */
public final class SessionRender {
    private SessionRender() {
    }

    /**
     * Renders {@code scene} with its own settings plus {@code options}, by lass's sampler and
     * {@code session}; the session is registered for the render only.
     */
    public static CapturingDisplay render(LoadedScene scene, RenderSession session, RenderOptions options) {
        LassSampler.register();
        session.register();
        try {
            scene.apply(options.sampler(LassSampler.NAME).parameter(RenderSession.OPTION, session.id()));
            CapturingDisplay display = new CapturingDisplay();
            Renderer.render(scene, display);
            return display;
        } finally {
            session.unregister();
        }
    }
}
