package org.lass.features;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * The one list of feature names, in order, shared by the ARFF writer, the trainer, the model file
 * and the query back ends. All features are numeric; the class attribute {@value #CLASS_NAME}
 * with values {@code no, yes} follows them.
 */
public final class FeatureSchema {
    public static final String RELATION_PREFIX = "lass-nodes";
    public static final String CLASS_NAME = "refine";
    public static final String CLASS_NO = "no";
    public static final String CLASS_YES = "yes";

    private static final String[] CORNERS = {"c00", "c01", "c10", "c11"};
    private static final String[] EXTENDED_NAMES = {
        "same_instance", "same_shader", "min_normal_dot", "contrast_scaled", "max_colour_diff", "alpha_count"
    };

    private static final String[] CONTEXT_NAMES = {
        "ctx_corner_dev", "ctx_ring_max_diff", "ctx_ring_change", "ctx_noise", "ctx_window_var",
        "parent_gain_mean", "parent_gain_max", "sibling_share", "child_index"
    };

    private final FeatureSet featureSet;
    private final List<String> names;

    private FeatureSchema(FeatureSet featureSet) {
        this.featureSet = featureSet;
        List<String> n = new ArrayList<>();
        n.add("level");
        for (String c : CORNERS) {
            n.add(c + "_r");
            n.add(c + "_g");
            n.add(c + "_b");
        }
        if (featureSet != FeatureSet.PAPER) {
            Collections.addAll(n, EXTENDED_NAMES);
        }
        if (featureSet == FeatureSet.CONTEXT) {
            Collections.addAll(n, CONTEXT_NAMES);
        }
        this.names = Collections.unmodifiableList(n);
    }

    private static final FeatureSchema PAPER = new FeatureSchema(FeatureSet.PAPER);
    private static final FeatureSchema EXTENDED = new FeatureSchema(FeatureSet.EXTENDED);
    private static final FeatureSchema CONTEXT = new FeatureSchema(FeatureSet.CONTEXT);

    public static FeatureSchema of(FeatureSet set) {
        return switch (set) {
            case PAPER -> PAPER;
            case EXTENDED -> EXTENDED;
            case CONTEXT -> CONTEXT;
        };
    }

    /** Position of a feature by name, or -1. */
    public int indexOf(String name) {
        return names.indexOf(name);
    }

    public FeatureSet featureSet() {
        return featureSet;
    }

    /** Feature names in order, without the class attribute. */
    public List<String> names() {
        return names;
    }

    public int size() {
        return names.size();
    }

    /** Relation name written into ARFF headers, naming the feature set so files identify themselves. */
    public String relationName() {
        return RELATION_PREFIX + "-" + featureSet.id();
    }

    @Override
    public String toString() {
        return "FeatureSchema(" + featureSet.id() + ", " + names.size() + " features)";
    }
}
