package org.lass.learning;

/**
 * The match's aim: how many patches in all make the learning's two costs least, from what the
 * match's bound cost a model of the first patches at the early check ({@link EarlyCheck}).
 *
 * @param share the samples of the cutoff at {@code RenderDefaults.MATCH_CONFIDENCE} beyond those of
 *     the point estimate's, as a share of the rule's on the held-out patches so far
 * @param heldOut the held-out patches so far
 */
record PatchAim(double share, int heldOut) {
    /** The patches in all for this render's probe ({@link #patches(double, int, double, double)}). */
    int patches(LearnBudget.Estimate budget) {
        return patches(share, heldOut, budget.costPerPatch(), budget.imageRuleSamples());
    }

    /**
     * The patches in all that make the learning's two costs least: the match's bound, {@code share}
     * of the rule's samples at {@code heldOut} held-out patches, narrows as one over the root of
     * their number (a bootstrap's spread), so n held out cost share * sqrt(heldOut / n) of the
     * render; each held-out patch and its training twin cost 2 * costPerPatch samples beyond the
     * rule, of the rule's imageRuleSamples. The sum is least at n = (A / 2c)^(2/3), with A = share *
     * sqrt(heldOut) and c = 2 * costPerPatch / imageRuleSamples; 2n patches in all, or 0 without
     * the figures.
     */
    static int patches(double share, int heldOut, double costPerPatch, double imageRuleSamples) {
        if (!(share > 0) || heldOut < 1 || !(costPerPatch > 0) || !(imageRuleSamples > 0)) {
            return 0;
        }
        double a = share * Math.sqrt(heldOut);
        double c = 2 * costPerPatch / imageRuleSamples;
        double n = Math.pow(a / (2 * c), 2.0 / 3);
        return (int) Math.min(1 << 20, 2 * Math.ceil(n));
    }
}
