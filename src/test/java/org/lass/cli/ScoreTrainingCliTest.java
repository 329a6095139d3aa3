package org.lass.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.model.CompiledTreesBackend;
import org.lass.model.ModelFile;
import org.lass.model.ModelTarget;
import org.lass.model.RefineClassifier;
import org.lass.render.Outputs;
import org.lass.render.PolicyChoice;
import org.lass.render.TrainingSettings;
import org.lass.testkit.JobRun;
import org.lass.testkit.Jobs;
import org.lass.training.RenderDefaults;

/**
 * A training render with a score target, then {@code lass train} on its score ARFF, which reads its target
 * from the header: the train command's report names the regression.
 */
class ScoreTrainingCliTest {
    @TempDir
    Path dir;

    @Test
    void scoreTargetFromRenderToTrain() throws Exception {
        Path arff = dir.resolve("s.arff");
        Path first = dir.resolve("s.model");
        // The training render, typed (render --train MODEL --target score --classifier reptree --folds 3 --arff FILE).
        JobRun.of(Jobs.of("edges.sc").withImage(Jobs.image(32, 24, 0, 2)).withPolicy(new PolicyChoice.Train(first, null))
            .withTraining(new TrainingSettings("reptree", 3, RenderDefaults.SEED, RenderDefaults.BALANCE, null, false,
                ModelTarget.SCORE, null)).withOutputs(new Outputs(null, null, null, null, arff))).result();
        assertTrue(Files.readString(arff).contains("@attribute label_score numeric"));
        ModelFile model = ModelFile.load(first);
        assertEquals(ModelTarget.SCORE, model.labels().target());
        RefineClassifier backend = model.backend(true);
        assertInstanceOf(CompiledTreesBackend.class, backend);
        assertTrue(backend.predictsScore());

        Path second = dir.resolve("t.model");
        CliRun r = CliRun.of("train", arff.toString(), "-o", second.toString(), "--classifier", "boost", "--balance",
            "error", "--folds", "3", "--report");
        r.ok();
        assertTrue(r.out().contains("regression of the label score"), r.out());
        ModelFile boosted = ModelFile.load(second);
        assertEquals(ModelTarget.SCORE, boosted.target());
        // AdditiveRegression stops before its 20 iterations once the residuals stop improving.
        assertTrue(boosted.backend(true).describe().matches("compiled AdditiveRegression score \\(\\d+ trees, \\d+ nodes\\)"),
            boosted.backend(true).describe());
    }
}
