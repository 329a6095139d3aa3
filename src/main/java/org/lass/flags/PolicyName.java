package org.lass.flags;

import java.util.Locale;

import org.lass.sampling.Policies;

/**
 * What {@code --policy} names: one of lass's built-in policies, or one of the two names only the
 * preview takes, each the preview's spelling of a render flag ({@code ipr}: Sunflow's progressive
 * sampler, render's {@code -ipr}; {@code learn}: {@code --learn}). Any other name is refused with
 * {@link Policies#parse}'s message, the same from every command.
 *
 * @param id the name as given on the command line, lowercase
 * @param builtIn the built-in policy, or null for a preview-only name
 * @param renderFlag for a preview-only name, the render flag it stands for; else null
 */
public record PolicyName(String id, Policies builtIn, String renderFlag) {
    /** Sunflow's progressive sampler, for a quick look in the preview. */
    public static final PolicyName IPR = new PolicyName("ipr", null, "-ipr");
    /** The preview's {@code --policy} spelling of {@code --learn}. */
    public static final PolicyName LEARN = new PolicyName("learn", null, "--learn");
    /** The preview's policy when none is given, by name (for {@code --policy}'s help). */
    public static final String PREVIEW_DEFAULT_NAME = "contrast";
    /** The preview's policy when none is given: Sunflow's contrast rule, through lass's sampler. */
    public static final Policies PREVIEW_DEFAULT = Policies.parse(PREVIEW_DEFAULT_NAME);

    /** The name {@code text} stands for (case-insensitive). */
    public static PolicyName parse(String text) {
        String t = text.trim().toLowerCase(Locale.ROOT);
        if (t.equals(IPR.id)) {
            return IPR;
        }
        if (t.equals(LEARN.id)) {
            return LEARN;
        }
        Policies policy = Policies.parse(text);
        return new PolicyName(policy.id(), policy, null);
    }

    /**
     * The built-in policy, for a command that takes no preview-only name.
     *
     * @throws org.lass.render.UsageException for a preview-only name, naming the flag to give instead
     */
    public Policies requireBuiltIn() {
        if (builtIn == null) {
            throw new org.lass.render.UsageException("--policy " + id + " is the preview's: give " + renderFlag
                + " instead");
        }
        return builtIn;
    }

    @Override
    public String toString() {
        return id;
    }
}
