package org.lass.model;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import weka.classifiers.trees.J48;
import weka.core.Instances;

/**
 * Writes the stored test model {@code src/test/resources/models/synthetic-paper-j48.lassmodel} and
 * its expected predictions. Run once by hand (the files are committed); {@link StoredModelTest}
 * checks that later versions keep loading the model and predicting the same.
 */
public final class StoredModelGenerator {
    static final String MODEL = "synthetic-paper-j48.lassmodel";
    static final String EXPECTED = "synthetic-paper-j48.expected.csv";
    static final int PROBES = 300;

    private StoredModelGenerator() {
    }

    /** The probe inputs: fixed by their seed, so the test regenerates the same ones. */
    static double[][] probes() {
        Random random = new Random(2024);
        double[][] out = new double[PROBES][];
        for (int i = 0; i < PROBES; i++) {
            out[i] = SyntheticData.features(FeatureSchema.of(FeatureSet.PAPER), random);
        }
        return out;
    }

    public static void main(String[] args) throws Exception {
        Path folder = Path.of(args.length > 0 ? args[0] : "src/test/resources/models");
        Instances data = SyntheticData.instances(FeatureSet.PAPER, 1500, 0.03, 77);
        J48 j48 = new J48();
        j48.setMinNumObj(10);
        j48.buildClassifier(data);
        ModelInfo info = ModelInfo.builder().featureSet(FeatureSet.PAPER).labelKind(LabelKind.MEAN).aaDepths(0, 2)
            .threshold(0.1).classifier(J48.class.getName(), ModelFile.options(j48))
            .trainingScene("synthetic (org.lass.model.SyntheticData, seed 77)", null)
            .instances(data.stream().filter(x -> x.classValue() == 0).count(), data.stream().filter(x -> x.classValue() == 1).count())
            .wekaVersion(weka.core.Version.VERSION).createdAt(java.time.Instant.now().toString())
            .origin(Provenance.ORIGIN_TRAINED).build();
        ModelFile model = ModelFile.of(j48, data, info).save(folder.resolve(MODEL));
        RefineClassifier weka = model.backend(false);
        StringBuilder csv = new StringBuilder("# P(refine) of the stored model for StoredModelGenerator.probes(), one per line\n");
        for (double[] f : probes()) {
            csv.append(Double.toString(weka.probabilityOfRefine(f))).append('\n');
        }
        write(folder.resolve(EXPECTED), csv.toString());
        System.out.println("wrote " + folder.resolve(MODEL) + " (" + Files.size(folder.resolve(MODEL)) + " bytes, tree size "
            + j48.measureTreeSize() + ")");
    }

    private static void write(Path file, String text) throws IOException {
        Files.writeString(file, text);
    }
}
