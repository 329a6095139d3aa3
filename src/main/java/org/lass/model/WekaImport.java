package org.lass.model;

import java.io.BufferedInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.time.Instant;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import weka.classifiers.Classifier;
import weka.core.Instance;
import weka.core.Instances;

/** A model saved by the Weka Explorer, wrapped as a lass {@link ModelFile} (see {@link ModelFile#importWekaModel}). */
final class WekaImport {
    private WekaImport() {
    }

    /**
     * Wraps a model saved by the Weka Explorer ({@code SerializationHelper}: the classifier, then
     * usually its header) trained on a lass ARFF. The ARFF's header must fit a lass feature set and
     * equal the model's header; metadata written by lass into the ARFF's comments is kept,
     * instance counts are taken from the ARFF, the rest is marked unknown.
     */
    static ModelFile importWekaModel(Path wekaModel, Path arff) throws IOException {
        if (!Files.isRegularFile(wekaModel)) {
            throw new NoSuchFileException(wekaModel.toString(), null, "Weka model file not found");
        }
        if (!Files.isRegularFile(arff)) {
            throw new NoSuchFileException(arff.toString(), null, "ARFF file not found");
        }
        Object[] objects;
        try (InputStream in = new BufferedInputStream(Files.newInputStream(wekaModel))) {
            objects = SafeObjects.readAll(in);
        } catch (SafeObjects.RefusedClassException e) {
            throw new ModelFileException("refused Weka model file " + wekaModel + ": it names class " + e.classname
                + ", which a Weka classifier does not need");
        } catch (Exception e) {
            throw new ModelFileException("not a Weka model file: " + wekaModel + " (" + e + ")");
        }
        if (objects.length == 0 || !(objects[0] instanceof Classifier classifier)) {
            throw new ModelFileException("not a Weka model file: " + wekaModel + " (no classifier in it)");
        }
        Instances arffHeader;
        long no = 0;
        long yes = 0;
        try (ArffInput input = ArffInput.open(arff)) {
            arffHeader = input.structure();
            FeatureSet set = WekaSchema.featureSetOf(arffHeader);
            if (set == null) {
                throw new IllegalArgumentException("ARFF " + arff + " is not a lass ARFF: "
                    + WekaSchema.firstMismatch(arffHeader, FeatureSchema.of(FeatureSet.PAPER)));
            }
            WekaSchema.check(arffHeader, FeatureSchema.of(set));
            arffHeader.setClassIndex(arffHeader.numAttributes() - 1);
            boolean score = ModelTarget.of(arffHeader) == ModelTarget.SCORE;
            ModelInfo comments = ArffInfo.read(arff);
            Double threshold = comments == null ? null : comments.labels().threshold();
            if (score && threshold == null) {
                throw new IllegalArgumentException("score ARFF " + arff + " does not give its label threshold"
                    + " (no lass-info comment): cannot count refine instances");
            }
            Instance row;
            while ((row = input.next(arffHeader)) != null) {
                if (row.classIsMissing()) {
                    continue;
                }
                if (score ? row.classValue() > threshold : (int) row.classValue() == 1) {
                    yes++;
                } else {
                    no++;
                }
            }
        }
        FeatureSet set = WekaSchema.featureSetOf(arffHeader);
        if (objects.length > 1 && objects[1] instanceof Instances modelHeader) {
            String mismatch = WekaSchema.firstMismatch(modelHeader, FeatureSchema.of(set));
            if (mismatch != null) {
                throw new IllegalArgumentException("Weka model " + wekaModel + " was not trained on a lass "
                    + set.id() + " ARFF: " + mismatch);
            }
        }
        ModelInfo fromComments = ArffInfo.read(arff);
        ModelInfo info = ModelInfo.builder()
            .featureSet(set)
            .target(ModelTarget.of(arffHeader))
            .classifier(classifier.getClass().getName(), ModelFile.options(classifier))
            .instances(no, yes)
            .wekaVersion(weka.core.Version.VERSION)
            .createdAt(Instant.now().toString())
            .origin(Provenance.ORIGIN_IMPORTED)
            .build()
            .mergedWith(fromComments, "the Weka model", "the ARFF comments");
        return ModelFile.of(classifier, arffHeader, info);
    }

}
