package org.lass.render;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Instant;
import java.time.temporal.ChronoUnit;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.lass.features.FeatureSet;
import org.lass.features.LabelRule;
import org.lass.io.AtomicFile;
import org.lass.io.JsonText;
import org.lass.model.ModelFile;
import org.lass.model.ModelFileException;
import org.lass.model.RefineClassifier;
import org.lass.sampling.SamplerSettings;

/**
 * A folder of models learned in renders ({@code render --store DIR}), one entry per {@link StoreKey}:
 * {@code DIR/KEY.model}, a lass model file as {@code --save-model} writes it, and beside it
 * {@code DIR/KEY.json}, the key's parts in plain text, the scene the model was learned on, the date
 * and what the learning cost (patches, seconds, samples) and rendered with (its outcome). A render
 * that learns looks its key up first; on a hit it renders with the stored model instead of learning
 * (at the stored cutoff when its probe's patches confirm it, else matched again), on a miss it
 * learns and, once the render succeeded, writes the entry.
 *
 * <p>Entries are untrusted input: they are read with {@link ModelFile#load} (bounded zip entries, the
 * deserialization allow-list) and checked against the render ({@link ModelFile#fitProblems}); an
 * entry that does not load, does not fit or cannot be queried is ignored with one line on standard
 * error ({@code lass: store: ignoring ENTRY: REASON}) and the render learns as on a miss, then
 * replaces it. Each file is written atomically (a temporary beside it, then a rename), the sidecar
 * before the model, so two renders writing one key at once each leave a whole entry (the last rename
 * wins) and a reader never sees a partial file; the model, not the sidecar, is what makes an entry.
 */
final class ModelStore {
    static final String MODEL_SUFFIX = ".model";
    static final String SIDECAR_SUFFIX = ".json";

    private final Path folder;

    ModelStore(Path folder) {
        this.folder = folder;
    }

    /**
     * A stored model that fits the render, with what its sidecar says of its learning (the model's
     * own metadata where the sidecar is missing or unreadable: then the cost is unknown, -1).
     */
    record Entry(Path file, ModelFile model, RefineClassifier backend, String learnedOn, String learnedAt, int patches,
                 double seconds, long samples, String outcome) {
        /**
         * Whether the learning that stored the model rendered its buckets with it at the stored cutoff
         * (its match found the model cheaper than the rule): only such a cutoff is worth checking on
         * a hit's probe instead of matching again. False when unknown.
         */
        boolean modelWon() {
            return RenderResult.Outcome.LEARNED.name().equals(outcome) && model.labels().cutoff() != null;
        }
    }

    /** What a look-up found: the entry, or none; {@code ignored} the reason an entry at the key was ignored. */
    record Lookup(Entry entry, String ignored) {
        boolean hit() {
            return entry != null;
        }
    }

    /**
     * What a learning cost, for the sidecar: patches traced at full depth, seconds and samples they and
     * training took; and what its buckets rendered with ({@link RenderResult.Outcome#name}).
     */
    record Cost(int patches, double seconds, long samples, String outcome) {
    }

    /** The model file of {@code key}. */
    Path modelFile(StoreKey key) {
        return folder.resolve(key.hex() + MODEL_SUFFIX);
    }

    /** The sidecar of {@code key}. */
    Path sidecarFile(StoreKey key) {
        return folder.resolve(key.hex() + SIDECAR_SUFFIX);
    }

    /**
     * Looks {@code key} up: the entry when one is there and fits a render of {@code grid} with these
     * features and label rule, queried compiled when {@code compiled} allows; else none, with the
     * line for an entry that is there but ignored printed on {@code err}.
     */
    Lookup find(StoreKey key, SamplerSettings grid, FeatureSet features, LabelRule rule, boolean compiled,
                PrintStream err) {
        Path file = modelFile(key);
        if (!Files.exists(file)) {
            return new Lookup(null, null);
        }
        String problem;
        try {
            ModelFile model = ModelFile.load(file);
            List<String> misfits = model.fitProblems(grid.minDepth, grid.maxDepth, features, rule.kind(),
                rule.threshold());
            if (!misfits.isEmpty()) {
                problem = "does not fit this render: " + String.join("; ", misfits);
            } else if (!key.target().equals(model.target().id())) {
                problem = "predicts " + model.target().id() + ", this render learns " + key.target();
            } else {
                RefineClassifier backend = model.backend(compiled);
                return new Lookup(entry(file, key, model, backend), null);
            }
        } catch (ModelFileException e) {
            problem = e.getMessage();
        } catch (RuntimeException e) {
            // A classifier whose structure does not fit its header, or a file that breaks the reader.
            problem = "not a usable lass model: " + (e.getMessage() == null ? e.toString() : e.getMessage());
        }
        String reason = oneLine(problem);
        err.println("lass: store: ignoring " + file + ": " + reason);
        return new Lookup(null, reason);
    }

    /** The entry of a loaded model, with its sidecar's figures where it can be read. */
    private Entry entry(Path file, StoreKey key, ModelFile model, RefineClassifier backend) {
        String learnedOn = model.info().provenance().trainingScene();
        String learnedAt = model.info().provenance().createdAt();
        int patches = -1;
        double seconds = -1;
        long samples = -1;
        String outcome = null;
        Path sidecar = sidecarFile(key);
        try {
            if (Files.isRegularFile(sidecar) && Files.size(sidecar) <= MAX_SIDECAR_BYTES) {
                Map<String, Object> fields = JsonText.readObject(Files.readString(sidecar, StandardCharsets.UTF_8));
                if (key.hex().equals(fields.get("key")) && fields.get("cost") instanceof Map<?, ?> cost) {
                    learnedOn = fields.get("learnedOn") instanceof String s ? s : learnedOn;
                    learnedAt = fields.get("learnedAt") instanceof String s ? s : learnedAt;
                    patches = cost.get("patches") instanceof Number n ? n.intValue() : -1;
                    seconds = cost.get("seconds") instanceof Number n ? n.doubleValue() : -1;
                    samples = cost.get("samples") instanceof Number n ? n.longValue() : -1;
                    outcome = fields.get("outcome") instanceof String o ? o : null;
                }
            }
        } catch (IOException | RuntimeException e) {
            // The sidecar only describes the entry: the model's own metadata stands in for it.
        }
        return new Entry(file, model, backend, learnedOn, learnedAt, patches, seconds, samples, outcome);
    }

    /** Largest sidecar read (a sidecar is a few hundred bytes). */
    static final long MAX_SIDECAR_BYTES = 64 * 1024;

    /**
     * Writes {@code model} as the entry of {@code key} (creating the folder), the sidecar first; each
     * atomically, replacing what was there.
     *
     * @return when it was written (ISO-8601, the sidecar's {@code learnedAt})
     */
    String write(StoreKey key, ModelFile model, String learnedOn, String sceneSet, Cost cost) throws IOException {
        Files.createDirectories(folder);
        Map<String, Object> fields = new LinkedHashMap<>();
        fields.put("key", key.hex());
        fields.put("entry", key.hex() + MODEL_SUFFIX);
        fields.put("keyParts", key.parts());
        fields.put("learnedOn", learnedOn);
        fields.put("sceneSet", sceneSet);
        String learnedAt = Instant.now().truncatedTo(ChronoUnit.SECONDS).toString();
        fields.put("learnedAt", learnedAt);
        Map<String, Object> costs = new LinkedHashMap<>();
        costs.put("patches", cost.patches());
        costs.put("seconds", cost.seconds());
        costs.put("samples", cost.samples());
        fields.put("cost", costs);
        fields.put("outcome", cost.outcome());
        AtomicFile.writeString(sidecarFile(key), JsonText.write(fields) + "\n", "store sidecar");
        model.save(modelFile(key));
        return learnedAt;
    }

    /**
     * What the store gave or took in a render: the entry a hit rendered with; else, when the render
     * learned {@code learned} (null: no model), the entry written, with what the learning cost from its
     * {@code learning} figures over an image of {@code pixels}. A store that cannot be written is said
     * on {@code err}; the render stands.
     */
    RenderResult.Stored result(StoreKey key, Lookup lookup, ModelFile learned, String scene, String sceneSet,
                               RenderResult.Learning learning, long pixels, RenderResult.CutoffCheck check,
                               PrintStream err) {
        String hex = key.hex();
        if (lookup.hit()) {
            Entry e = lookup.entry();
            return new RenderResult.Stored(hex, e.file().toString(), true, false, e.learnedOn(), e.learnedAt(),
                e.patches(), e.seconds(), e.samples(), null, e.outcome(), check);
        }
        Path file = modelFile(key);
        RenderResult.Stored none = new RenderResult.Stored(hex, file.toString(), false, false, null, null, -1, -1, -1,
            lookup.ignored(), null, null);
        if (learned == null || learning == null || learning.patches() == null) {
            return none;
        }
        RenderResult.Patches p = learning.patches();
        double seconds = p.seconds() + (learning.cost() == null ? 0 : learning.cost().learnSeconds());
        // Per pixel of the patches (their share of the image), filter border included.
        long samples = Math.round(p.samplesPerPixel() * p.imageShare() * pixels);
        try {
            String outcome = learning.outcome().name();
            String at = write(key, learned, scene, sceneSet, new Cost(p.count(), seconds, samples, outcome));
            return new RenderResult.Stored(hex, file.toString(), false, true, scene, at, p.count(), seconds, samples,
                lookup.ignored(), outcome, null);
        } catch (IOException | RuntimeException e) {
            err.println("lass: store: cannot write " + file + ": " + e.getMessage());
            return none;
        }
    }

    /** A reason on one line, at most 300 characters. */
    private static String oneLine(String text) {
        String line = String.valueOf(text).replaceAll("\\s*[\\r\\n]+\\s*", " ").trim();
        return line.length() <= 300 ? line : line.substring(0, 297) + "...";
    }
}
