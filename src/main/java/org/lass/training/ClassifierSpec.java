package org.lass.training;

import org.lass.features.FeatureSchema;
import org.lass.model.ModelTarget;
import org.lass.model.WekaSchema;
import weka.classifiers.Classifier;
import weka.classifiers.bayes.NaiveBayes;
import weka.classifiers.meta.AdditiveRegression;
import weka.classifiers.meta.LogitBoost;
import weka.classifiers.trees.J48;
import weka.classifiers.trees.M5P;
import weka.classifiers.trees.REPTree;
import weka.classifiers.trees.RandomForest;
import weka.core.Capabilities;
import weka.core.OptionHandler;
import weka.core.Utils;

/**
 * A parsed {@code --classifier}: an untrained, configured Weka classifier, and whether it is a
 * plain {@code j48} (whose size the trainer may choose).
 */
public record ClassifierSpec(Classifier template, boolean plainJ48, String text) {
    /**
     * Options of the short names when none are given: fixed, fast settings (no grid search).
     * {@code reptree}'s is public: {@code --classifier}'s help prints it ({@code --learn}'s classifier).
     */
    public static final String REPTREE_DEFAULTS = "-M 20";
    static final String FOREST_DEFAULTS = "-I 10 -depth 8 -M 20 -num-slots 1";
    static final String M5P_DEFAULTS = "-M 20";
    static final String BOOST_SCORE_DEFAULTS = "-S 0.5 -I 20 -W " + REPTree.class.getName() + " -- -M 20 -L 6";
    static final String BOOST_CLASS_DEFAULTS = "-I 20 -W " + REPTree.class.getName() + " -- -M 20 -L 6";

    /** As {@link #parse(String, ModelTarget)} for a class ARFF. */
    public static ClassifierSpec parse(String spec) {
        return parse(spec, ModelTarget.CLASS);
    }

    /**
     * Parses a classifier for an ARFF with the given target: {@code j48}, {@code nb} (class),
     * {@code reptree}, {@code rf} (RandomForest; class or score), {@code m5p} (score),
     * {@code boost} (AdditiveRegression over REPTree for a score, LogitBoost over REPTree for a
     * class), each optionally followed by Weka options (without them: fixed fast defaults), or a
     * Weka class name with options.
     *
     * @throws IllegalArgumentException naming the unknown class, the bad options, or a classifier
     *     that cannot predict this target
     */
    public static ClassifierSpec parse(String spec, ModelTarget target) {
        String[] parts;
        try {
            parts = Utils.splitOptions(spec.trim());
        } catch (Exception e) {
            throw new IllegalArgumentException("cannot parse classifier '" + spec + "': " + e.getMessage());
        }
        if (parts.length == 0) {
            throw new IllegalArgumentException("classifier must be given (" + NAMES + " or a Weka class name)");
        }
        String name = parts[0];
        String[] options = new String[parts.length - 1];
        System.arraycopy(parts, 1, options, 0, options.length);
        String lower = name.toLowerCase(java.util.Locale.ROOT);
        String className = switch (lower) {
            case "j48" -> J48.class.getName();
            case "nb", "naivebayes" -> NaiveBayes.class.getName();
            case "reptree" -> REPTree.class.getName();
            case "m5p" -> M5P.class.getName();
            case "rf", "randomforest" -> RandomForest.class.getName();
            case "boost" -> target == ModelTarget.SCORE ? AdditiveRegression.class.getName() : LogitBoost.class.getName();
            default -> name;
        };
        if (options.length == 0) {
            String defaults = switch (lower) {
                case "reptree" -> REPTREE_DEFAULTS;
                case "m5p" -> M5P_DEFAULTS;
                case "rf", "randomforest" -> FOREST_DEFAULTS;
                case "boost" -> target == ModelTarget.SCORE ? BOOST_SCORE_DEFAULTS : BOOST_CLASS_DEFAULTS;
                default -> "";
            };
            try {
                options = Utils.splitOptions(defaults);
            } catch (Exception e) {
                throw new IllegalStateException(e);
            }
        }
        Class<?> c;
        try {
            c = Class.forName(className);
        } catch (ClassNotFoundException | LinkageError e) {
            throw new IllegalArgumentException("unknown classifier '" + name + "' (expected " + NAMES + " or a Weka class name"
                + " such as weka.classifiers.trees.RandomForest)");
        }
        if (!Classifier.class.isAssignableFrom(c)) {
            throw new IllegalArgumentException("'" + className + "' is not a Weka classifier");
        }
        String optionText = String.join(" ", options);
        Classifier classifier;
        try {
            // Instantiated directly: Weka's forName would scan the class path for a matching scheme.
            classifier = (Classifier) c.getDeclaredConstructor().newInstance();
        } catch (ReflectiveOperationException | RuntimeException e) {
            throw new IllegalArgumentException("cannot create classifier " + className + ": " + e);
        }
        if (options.length > 0) {
            if (!(classifier instanceof OptionHandler handler)) {
                throw new IllegalArgumentException(className + " takes no options, got '" + optionText + "'");
            }
            try {
                String[] rest = options.clone();
                handler.setOptions(rest);
                Utils.checkForRemainingOptions(rest);
            } catch (Exception e) {
                throw new IllegalArgumentException("bad options for " + className + " '" + optionText + "': " + e.getMessage());
            }
        }
        checkTarget(classifier, name, target);
        boolean plainJ48 = c == J48.class && options.length == 0;
        return new ClassifierSpec(classifier, plainJ48, spec.trim());
    }

    private static final String NAMES = "j48, nb, reptree, m5p, rf, boost";

    /** Refuses a classifier that cannot learn the target (Weka's capabilities say which class types it handles). */
    private static void checkTarget(Classifier classifier, String name, ModelTarget target) {
        Capabilities caps = classifier.getCapabilities();
        if (target == ModelTarget.SCORE && !caps.handles(Capabilities.Capability.NUMERIC_CLASS)) {
            throw new IllegalArgumentException("classifier '" + name + "' predicts a class, but this ARFF's target is the"
                + " numeric label score '" + WekaSchema.SCORE_NAME + "': use reptree, m5p, rf or boost, or write a class ARFF"
                + " (--target class)");
        }
        if (target == ModelTarget.CLASS && !caps.handles(Capabilities.Capability.NOMINAL_CLASS)) {
            throw new IllegalArgumentException("classifier '" + name + "' predicts a number, but this ARFF's target is the"
                + " class '" + FeatureSchema.CLASS_NAME + "': use j48, nb, reptree, rf or boost, or write a score ARFF"
                + " (--target score)");
        }
    }

    /** A J48 with the given pruning confidence and minimum leaf size. */
    public static J48 j48(double confidence, int minLeaf) {
        J48 j = new J48();
        j.setConfidenceFactor((float) confidence);
        j.setMinNumObj(minLeaf);
        return j;
    }
}
