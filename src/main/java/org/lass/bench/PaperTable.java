package org.lass.bench;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.learning.TrainingObserver;
import org.lass.model.ModelInfo;
import org.lass.render.ImageSettings;
import org.lass.sampling.FullPolicy;
import org.lass.sampling.RenderSession;
import org.lass.scene.LoadedScene;
import org.lass.scene.SceneLoader;
import org.lass.training.ArffStreamWriter;
import org.lass.training.Balance;
import org.lass.training.CvFigures;
import org.lass.training.Trainer;
import org.lass.training.TrainerOptions;
import org.lass.training.TrainingResult;

/**
 * Our version of the paper's Figure 1: cross-validation of NB, DT (J48), NB+ and DT+ (+ means
 * T = 0.02 instead of 0.1) at depths 1 and 2, with the paper's features and label and Weka's default
 * options, reported with the class balance and the refine class's recall and precision, which the
 * paper's accuracy figure leaves out.
 */
public final class PaperTable {
    /** One cell of the table. */
    public record Entry(int depth, String name, double threshold, String classifier, long instances, long yes,
                        long kept, CvFigures cv, double trainSeconds, String size) {
    }

    private PaperTable() {
    }

    public static List<Entry> run(Path scenePath, int width, int height, String filter, int folds, int maxInstances,
                                  Path work, PrintStream log) throws IOException {
        Files.createDirectories(work);
        // Loaded once for its hash (the ARFF headers'); each render loads it as its job says.
        LoadedScene scene = SceneLoader.load(scenePath);
        List<Entry> entries = new ArrayList<>();
        double[] thresholds = {0.1, 0.02};
        FeatureSchema schema = FeatureSchema.of(FeatureSet.PAPER);
        for (int depth = 1; depth <= 2; depth++) {
            log.printf(Locale.ROOT, "[paper-table] full-depth pass at aa 0 %d%n", depth);
            RenderSession full = new RenderSession("full", s -> new FullPolicy());
            List<ArffStreamWriter> writers = new ArrayList<>();
            for (double t : thresholds) {
                ModelInfo info = ModelInfo.builder().featureSet(FeatureSet.PAPER).labelKind(LabelKind.MEAN)
                    .aaDepths(0, depth).threshold(t).trainingScene(scenePath.toString(), scene.contentHash()).build();
                ArffStreamWriter w = new ArffStreamWriter(work.resolve("paper-d" + depth + "-t" + t + ".arff.gz"),
                    schema, info);
                writers.add(w);
                full.addObserver(new TrainingObserver(schema, new org.lass.features.LabelRule(LabelKind.MEAN, t, org.lass.features.LabelRule.PAPER_LEVEL_SCALE), w::write));
            }
            try {
                Run.lass(scenePath, ImageSettings.SCENE.withResolution(width, height).withAntiAliasing(0, depth)
                    .withFilter(filter).withThreads(0), full, log);
                for (ArffStreamWriter w : writers) {
                    w.close();
                }
            } catch (RuntimeException | IOException e) {
                writers.forEach(ArffStreamWriter::abort);
                throw e;
            }
            for (int i = 0; i < thresholds.length; i++) {
                for (String classifier : new String[] {"nb", "j48"}) {
                    String name = (classifier.equals("nb") ? "NB" : "DT") + (thresholds[i] == 0.02 ? "+" : "");
                    log.printf(Locale.ROOT, "[paper-table] depth %d %s%n", depth, name);
                    TrainerOptions opts = new TrainerOptions();
                    opts.classifier = classifier;
                    opts.balance = Balance.NONE;
                    opts.selectJ48 = false;
                    opts.folds = folds;
                    opts.maxInstances = maxInstances;
                    Path model = work.resolve("paper-d" + depth + "-" + name.replace("+", "plus") + ".model");
                    TrainingResult r = Trainer.trainFromArff(writers.get(i).target(), model, opts, null);
                    entries.add(new Entry(depth, name, thresholds[i], classifier, r.report().countsNo()
                        + r.report().countsYes(), r.report().countsYes(), r.report().keptNo() + r.report().keptYes(),
                        r.report().cv(), r.report().trainMillis() / 1000.0,
                        BenchText.modelSize(r.report().modelSize())));
                }
            }
        }
        return entries;
    }

    public static String markdown(List<Entry> entries) {
        StringBuilder md = new StringBuilder();
        md.append("| depth | model | T | nodes | refine share | accuracy | never-refine accuracy | kappa "
            + "| refine recall | refine precision | refine F1 | model size |\n");
        md.append("|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
        for (Entry e : entries) {
            CvFigures cv = e.cv();
            md.append(String.format(Locale.ROOT, "| %d | %s | %s | %d | %.1f%% | %.2f%% | %.2f%% | %.3f | %.3f | %.3f | %.3f | %s |%n",
                e.depth(), e.name(), BenchText.trim(e.threshold()), e.instances(),
                100.0 * e.yes() / Math.max(1, e.instances()), 100 * cv.accuracy(), 100 * cv.neverRefineAccuracy(),
                cv.kappa(), cv.recall(), cv.precision(), cv.f1(), e.size()));
        }
        return md.toString();
    }
}
