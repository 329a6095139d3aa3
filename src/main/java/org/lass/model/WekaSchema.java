package org.lass.model;

import java.util.ArrayList;
import java.util.List;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import weka.core.Attribute;
import weka.core.Instances;

/**
 * Turns a {@link FeatureSchema} into a Weka header and checks Weka headers against a schema. The
 * last attribute is the target: the nominal class {@code refine {no,yes}} or the numeric label
 * score {@value #SCORE_NAME} ({@link ModelTarget}).
 */
public final class WekaSchema {
    /** Name of the numeric target attribute of score ARFFs and regression models. */
    public static final String SCORE_NAME = "label_score";

    private WekaSchema() {
    }

    /** Throws {@link IllegalArgumentException} unless the class attribute is last and the class index set. */
    public static void requireClassLast(Instances header) {
        if (header.classIndex() != header.numAttributes() - 1) {
            throw new IllegalArgumentException("Weka header must have its class attribute last and the class index set");
        }
    }

    /** The index of the class value {@code yes} in a class model's header; an error when it has none. */
    static int yesIndex(Instances header) {
        int yes = header.classAttribute().indexOfValue(FeatureSchema.CLASS_YES);
        if (yes < 0) {
            throw new IllegalArgumentException("class attribute has no value '" + FeatureSchema.CLASS_YES + "'");
        }
        return yes;
    }

    /** An empty Weka header: the schema's numeric features in order, then the nominal class {no, yes}. */
    public static Instances header(FeatureSchema schema) {
        return header(schema, ModelTarget.CLASS);
    }

    /** An empty Weka header: the schema's numeric features in order, then the target attribute. */
    public static Instances header(FeatureSchema schema, ModelTarget target) {
        ArrayList<Attribute> attributes = new ArrayList<>();
        for (String name : schema.names()) {
            attributes.add(new Attribute(name));
        }
        attributes.add(target == ModelTarget.SCORE ? new Attribute(SCORE_NAME)
            : new Attribute(FeatureSchema.CLASS_NAME, List.of(FeatureSchema.CLASS_NO, FeatureSchema.CLASS_YES)));
        Instances header = new Instances(schema.relationName(), attributes, 0);
        header.setClassIndex(attributes.size() - 1);
        return header;
    }

    /**
     * The first way {@code header} differs from {@code schema}, as a sentence, or {@code null} when
     * it fits: same numeric features in the same order, and a last attribute {@code refine} with
     * values {@code no, yes} in that order, or the numeric {@value #SCORE_NAME}. The relation name is not compared (Weka filters rename it).
     */
    public static String firstMismatch(Instances header, FeatureSchema schema) {
        List<String> names = schema.names();
        int expected = names.size() + 1;
        int n = Math.min(header.numAttributes(), names.size());
        for (int i = 0; i < n; i++) {
            Attribute a = header.attribute(i);
            if (!a.name().equals(names.get(i))) {
                return "attribute " + (i + 1) + " is '" + a.name() + "', the " + schema.featureSet().id()
                    + " feature set expects '" + names.get(i) + "'";
            }
            if (!a.isNumeric()) {
                return "attribute '" + a.name() + "' is " + Attribute.typeToString(a) + ", expected numeric";
            }
        }
        if (header.numAttributes() < names.size()) {
            return "header has " + header.numAttributes() + " attributes, the " + schema.featureSet().id()
                + " feature set needs " + names.size() + " features and the class '" + FeatureSchema.CLASS_NAME
                + "' (next missing: '" + names.get(header.numAttributes()) + "')";
        }
        if (header.numAttributes() == names.size()) {
            return "header lacks the class attribute '" + FeatureSchema.CLASS_NAME + "' {no,yes} (or the score '"
                + SCORE_NAME + "' numeric)";
        }
        Attribute cls = header.attribute(names.size());
        boolean score = cls.name().equals(SCORE_NAME);
        if (!cls.name().equals(FeatureSchema.CLASS_NAME) && !score) {
            return "attribute " + (names.size() + 1) + " is '" + cls.name() + "', expected the class attribute '"
                + FeatureSchema.CLASS_NAME + "' (or the score '" + SCORE_NAME + "')";
        }
        if (score && !cls.isNumeric()) {
            return "score attribute '" + SCORE_NAME + "' must be numeric, found " + Attribute.typeToString(cls);
        }
        if (!score && (!cls.isNominal() || cls.numValues() != 2 || !cls.value(0).equals(FeatureSchema.CLASS_NO)
            || !cls.value(1).equals(FeatureSchema.CLASS_YES))) {
            return "class attribute '" + FeatureSchema.CLASS_NAME + "' must be nominal {no,yes}, found "
                + Attribute.typeToString(cls) + (cls.isNominal() ? " " + values(cls) : "");
        }
        if (header.numAttributes() > expected) {
            return "header has " + (header.numAttributes() - expected) + " extra attribute(s) after the class, first '"
                + header.attribute(expected).name() + "'";
        }
        if (header.classIndex() >= 0 && header.classIndex() != names.size()) {
            return "class index is set to attribute '" + header.classAttribute().name() + "', expected '"
                + cls.name() + "'";
        }
        return null;
    }

    /** Throws {@link IllegalArgumentException} with the first mismatch; sets the class index when it fits. */
    public static void check(Instances header, FeatureSchema schema) {
        String mismatch = firstMismatch(header, schema);
        if (mismatch != null) {
            throw new IllegalArgumentException("Weka header does not fit the " + schema.featureSet().id()
                + " feature set: " + mismatch);
        }
        header.setClassIndex(schema.size());
    }

    /** The feature set named by a relation {@code lass-nodes-<set>}, or {@code null} when it names none. */
    public static FeatureSet featureSetOfRelation(String relationName) {
        String prefix = FeatureSchema.RELATION_PREFIX + "-";
        if (relationName == null || !relationName.startsWith(prefix)) {
            return null;
        }
        String rest = relationName.substring(prefix.length());
        for (FeatureSet f : FeatureSet.values()) {
            if (rest.equals(f.id()) || rest.startsWith(f.id() + "-")) {
                return f;
            }
        }
        return null;
    }

    /** Guesses the feature set from the attribute names (the set whose schema fits), or {@code null}. */
    public static FeatureSet featureSetOf(Instances header) {
        FeatureSet byName = featureSetOfRelation(header.relationName());
        if (byName != null && firstMismatch(header, FeatureSchema.of(byName)) == null) {
            return byName;
        }
        for (FeatureSet f : FeatureSet.values()) {
            if (firstMismatch(header, FeatureSchema.of(f)) == null) {
                return f;
            }
        }
        return byName;
    }

    private static String values(Attribute a) {
        StringBuilder b = new StringBuilder("{");
        for (int i = 0; i < a.numValues(); i++) {
            b.append(i > 0 ? "," : "").append(a.value(i));
        }
        return b.append('}').toString();
    }
}
