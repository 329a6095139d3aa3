package org.lass.bench;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.lass.features.FeatureSchema;
import org.lass.image.ImageBuffer;
import org.lass.image.ImageIo;
import org.lass.learning.TrainingObserver;
import org.lass.model.ModelInfo;
import org.lass.sampling.FullDepthStore;
import org.lass.sampling.FullPolicy;
import org.lass.sampling.RenderSession;
import org.lass.scene.LoadedScene;
import org.lass.training.ArffStreamWriter;

/**
 * The bench's one full-depth render and what it leaves: the reference every row is measured
 * against (also written as reference.png), the recorded samples every replay copies, and one
 * training set per variant in the work folder.
 *
 * @param orderDependentCache whether the scene's shading cache depends on the order of
 *     evaluation, so that replays are not exact
 */
record FullDepthPass(ImageBuffer reference, FullDepthStore store, boolean orderDependentCache) {

    /** Renders the pass; notes its time (and a replay warning) in {@code notes}. */
    static FullDepthPass render(BenchRunner.Config config, LoadedScene scene, Path work, PrintStream log,
                                Map<String, String> notes) throws IOException {
        int depth = config.aaMax();
        BenchText.progress(log, "full-depth pass at aa " + config.aaMin() + " " + depth
            + ", recording samples and training sets");
        FullDepthStore store = new FullDepthStore();
        RenderSession full = new RenderSession("full", s -> new FullPolicy()).addObserver(store);
        Map<String, ArffStreamWriter> writers = new LinkedHashMap<>();
        // Variants that differ only in their target share one observer: features and scores are computed once.
        Map<String, List<ArffStreamWriter>> byRule = new LinkedHashMap<>();
        Map<String, Variant> ruleVariant = new LinkedHashMap<>();
        for (ModelSpec spec : config.models) {
            Variant v = spec.variant();
            if (writers.containsKey(v.id())) {
                continue;
            }
            ModelInfo info = ModelInfo.builder().featureSet(v.featureSet()).labelKind(v.label())
                .aaDepths(config.aaMin(), depth).threshold(v.threshold()).levelScale(v.levelScale()).target(v.target())
                .trainingScene(config.scene.toString(), scene.contentHash()).build();
            ArffStreamWriter w = new ArffStreamWriter(work.resolve(v.id() + ".arff.gz"), FeatureSchema.of(v.featureSet()),
                info, v.target());
            writers.put(v.id(), w);
            String key = v.featureSet().id() + " " + v.rule();
            byRule.computeIfAbsent(key, k -> new ArrayList<>()).add(w);
            ruleVariant.putIfAbsent(key, v);
        }
        for (Map.Entry<String, List<ArffStreamWriter>> e : byRule.entrySet()) {
            Variant v = ruleVariant.get(e.getKey());
            List<ArffStreamWriter> sinks = e.getValue();
            full.addObserver(new TrainingObserver(FeatureSchema.of(v.featureSet()), v.rule(), (features, score, refine) -> {
                for (ArffStreamWriter w : sinks) {
                    w.write(features, score, refine);
                }
            }));
        }
        Run fullRun;
        long dumpStart = System.nanoTime();
        try {
            fullRun = Run.lass(config.scene, config.image, full, log);
            for (ArffStreamWriter w : writers.values()) {
                w.close();
            }
        } catch (RuntimeException | IOException e) {
            writers.values().forEach(ArffStreamWriter::abort);
            throw e;
        }
        double dumpSeconds = (System.nanoTime() - dumpStart) / 1e9;
        ImageBuffer reference = fullRun.image();
        ImageIo.writePng(reference.toDisplayImage(), config.out.resolve("reference.png"));
        notes.put("full-depth pass with training sets", String.format(Locale.ROOT, "%.1f s", dumpSeconds));
        boolean orderDependentCache = scene.usesOrderDependentCache();
        if (orderDependentCache) {
            String warning = "the scene uses an order-dependent shading cache (irradiance cache): replayed rows"
                + " (source replayed-inexact, the oracle among them) and context-ordered renders are not exact";
            notes.put("warning", warning);
            log.println("warning: " + warning);
        }
        return new FullDepthPass(reference, store, orderDependentCache);
    }
}
