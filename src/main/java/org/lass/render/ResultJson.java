package org.lass.render;

import org.lass.io.JsonText;

/**
 * A {@link RenderResult} as JSON ({@code lass render --json}): one object on one line, its fields
 * named as the record's components, absent sections {@code null}. lass's JSON conventions
 * ({@link JsonText}) hold, so an infinite PSNR (an image equal to its reference) is {@code null}.
 */
public final class ResultJson {
    private ResultJson() {
    }

    /** The result as one line of JSON, without a line break. */
    public static String write(RenderResult result) {
        return JsonText.writeCompact(result);
    }
}
