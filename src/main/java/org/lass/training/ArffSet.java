package org.lass.training;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import org.lass.features.FeatureSet;
import org.lass.io.JsonText;
import org.lass.io.Sha256;
import org.lass.model.ArffInfo;
import org.lass.model.ArffInput;
import org.lass.model.ModelInfo;
import org.lass.model.Provenance;
import weka.core.DenseInstance;
import weka.core.Instance;
import weka.core.Instances;

/**
 * Several lass ARFFs trained as one model (a model of several scenes): they must share their
 * attributes and the metadata a model depends on ({@link #MODEL_FIELDS}); each is sampled as a single
 * ARFF is ({@link ArffSample}) to an even share of the instance limit, and the kept instances of
 * each scene are reweighted so that every scene carries the same total weight, whatever its size.
 */
public final class ArffSet {
    /** The {@code % lass-info} fields that must agree: what a model's fit check and labels depend on. */
    public static final List<String> MODEL_FIELDS = List.of("featureSet", "labelKind", "target", "aaMinDepth",
        "aaMaxDepth", "threshold", "levelScale");

    private ArffSet() {
    }

    /** One ARFF of the set: its metadata (null when it has none) and its attributes. */
    private record Input(Path arff, ModelInfo info, Instances structure) {
    }

    /**
     * What one ARFF gave: its scene (from its metadata, else the file name) and its sample.
     *
     * @param weightShare the share of the merged data's total weight its instances carry (1/k)
     */
    public record Part(Path arff, String scene, String sceneSha256, LoadedData data, double weightShare) {
    }

    /** The merged sample, the parts it came from and the metadata they share. */
    public record Merged(LoadedData data, List<Part> parts, ModelInfo info) {
    }

    /**
     * {@code null} when the ARFFs can train one model, else one line naming the two files and what
     * differs (an attribute, or a field of {@link #MODEL_FIELDS}).
     *
     * @throws IOException when a file cannot be read
     * @throws IllegalArgumentException when a file is not an ARFF
     */
    public static String firstMismatch(List<Path> arffs) throws IOException {
        List<Input> inputs = read(arffs);
        Input first = inputs.get(0);
        Map<String, Object> firstFields = modelFields(first.info());
        for (Input other : inputs.subList(1, inputs.size())) {
            String header = other.structure().equalHeadersMsg(first.structure());
            if (header != null) {
                return "ARFF " + other.arff() + " and ARFF " + first.arff() + " have different attributes: " + header;
            }
            Map<String, Object> fields = modelFields(other.info());
            for (String field : MODEL_FIELDS) {
                Object a = firstFields.get(field);
                Object b = fields.get(field);
                if (!Objects.equals(a, b)) {
                    return "ARFF " + other.arff() + " and ARFF " + first.arff() + " differ in lass-info " + field + ": "
                        + text(b) + " against " + text(a);
                }
            }
        }
        return null;
    }

    private static String text(Object v) {
        return v == null ? "(none)" : v.toString();
    }

    private static Map<String, Object> modelFields(ModelInfo info) {
        return info == null ? Map.of() : JsonText.toMap(info);
    }

    /**
     * The one check of the ARFFs a training reads: at least one, each an existing file.
     *
     * @throws IllegalArgumentException for none
     * @throws IOException naming the first that is not a file
     */
    static void requireFiles(List<Path> arffs) throws IOException {
        if (arffs.isEmpty()) {
            throw new IllegalArgumentException("no ARFF given");
        }
        for (Path arff : arffs) {
            if (!Files.isRegularFile(arff)) {
                throw new IOException("ARFF file not found: " + arff);
            }
        }
    }

    private static List<Input> read(List<Path> arffs) throws IOException {
        requireFiles(arffs);
        List<Input> inputs = new ArrayList<>();
        for (Path arff : arffs) {
            ModelInfo info = ArffInfo.read(arff);
            ArffSample.targetOf(arff);
            try (ArffInput in = ArffInput.open(arff)) {
                Instances structure = in.structure();
                structure.setClassIndex(structure.numAttributes() - 1);
                inputs.add(new Input(arff, info, structure));
            }
        }
        return inputs;
    }

    /**
     * Checks the ARFFs agree, samples each to {@code maxInstances / k} and merges them, each scene
     * reweighted to an equal share of the total weight.
     *
     * @param featureSet the feature set expected, or null to take the ARFFs'
     * @param threshold for score ARFFs, the label threshold T (else null)
     * @throws IllegalArgumentException when they differ, or the limit leaves fewer than 2 instances each
     */
    static Merged load(List<Path> arffs, int maxInstances, long seed, FeatureSet featureSet, Double threshold,
                       double levelScale) throws IOException {
        String mismatch = firstMismatch(arffs);
        if (mismatch != null) {
            throw new IllegalArgumentException(mismatch);
        }
        int share = maxInstances / arffs.size();
        if (share < 2) {
            throw new IllegalArgumentException("max instances " + maxInstances + " leaves fewer than 2 for each of the "
                + arffs.size() + " ARFFs");
        }
        List<LoadedData> loaded = new ArrayList<>();
        double[] weights = new double[arffs.size()];
        double total = 0;
        for (int i = 0; i < arffs.size(); i++) {
            LoadedData d = ArffSample.load(arffs.get(i), share, seed, featureSet, threshold, levelScale);
            loaded.add(d);
            weights[i] = d.data().sumOfWeights();
            total += weights[i];
        }
        Instances first = loaded.get(0).data();
        int size = 0;
        for (LoadedData d : loaded) {
            size += d.data().numInstances();
        }
        Instances merged = new Instances(first, size);
        long no = 0;
        long yes = 0;
        long keptNo = 0;
        long keptYes = 0;
        long skipped = 0;
        List<Part> parts = new ArrayList<>();
        List<Provenance.TrainingScene> scenes = new ArrayList<>();
        for (int i = 0; i < loaded.size(); i++) {
            LoadedData d = loaded.get(i);
            // Every scene carries total / k: a small render counts as much as a large one.
            double factor = total / arffs.size() / weights[i];
            for (int j = 0; j < d.data().numInstances(); j++) {
                Instance x = d.data().instance(j);
                merged.add(new DenseInstance(x.weight() * factor, x.toDoubleArray()));
            }
            no += d.totalNo();
            yes += d.totalYes();
            keptNo += d.keptNo();
            keptYes += d.keptYes();
            skipped += d.skippedMissingClass();
            ModelInfo info = ArffInfo.read(arffs.get(i));
            String scene = info != null && info.provenance().trainingScene() != null ? info.provenance().trainingScene()
                : arffs.get(i).getFileName().toString();
            String sha = info == null ? null : info.provenance().trainingSceneSha256();
            parts.add(new Part(arffs.get(i), scene, sha, d, 1.0 / arffs.size()));
            scenes.add(new Provenance.TrainingScene(scene, sha, arffs.get(i).getFileName().toString(), d.totalNo(),
                d.totalYes()));
        }
        ModelInfo base = ArffInfo.read(arffs.get(0));
        ModelInfo.Builder info = (base == null ? ModelInfo.builder().build() : base).toBuilder()
            .trainingScene(summary(parts), combinedHash(parts))
            .trainingScenes(scenes);
        LoadedData data = new LoadedData(merged, loaded.get(0).featureSet(), no, yes, keptNo, keptYes, skipped);
        return new Merged(data, List.copyOf(parts), info.build());
    }

    /** "general: 3 scenes (a.sc, b.sc, c.java)": the scenes' file names. */
    static String summary(List<Part> parts) {
        List<String> names = new ArrayList<>();
        for (Part p : parts) {
            String scene = p.scene();
            names.add(scene.substring(Math.max(scene.lastIndexOf('/'), scene.lastIndexOf('\\')) + 1));
        }
        return "general: " + parts.size() + " scenes (" + String.join(", ", names) + ")";
    }

    /** SHA-256 of the scenes' hashes, one a line in input order; null when one is unknown. */
    static String combinedHash(List<Part> parts) {
        StringBuilder lines = new StringBuilder();
        for (Part p : parts) {
            if (p.sceneSha256() == null) {
                return null;
            }
            lines.append(p.sceneSha256()).append('\n');
        }
        return Sha256.hex(lines.toString().getBytes(StandardCharsets.UTF_8));
    }
}
