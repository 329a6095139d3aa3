package org.lass.hard;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static org.lass.testkit.Args.concat;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.model.CompiledTreesBackend;
import org.lass.model.ModelFile;
import org.lass.model.ModelTarget;
import org.lass.model.RefineClassifier;
import org.lass.cli.CliRun;

/** {@code render --train --target score}, then {@code train} on the score ARFF, which reads its target from the header. */
class ScoreTrainingCliTest {
    @TempDir
    Path dir;

    @Test
    void scoreTargetFromRenderToTrain() throws Exception {
        Path arff = dir.resolve("s.arff");
        Path first = dir.resolve("s.model");
        Hard.cli(concat(concat(new String[] {"render", BadInputTest.EDGES},
            BadInputTest.SMALL), new String[] {"--train", first.toString(), "--target", "score", "--classifier", "reptree",
            "--folds", "3", "-aa", "0", "2", "--arff", arff.toString()})).ok();
        assertTrue(Files.readString(arff).contains("@attribute label_score numeric"));
        ModelFile model = ModelFile.load(first);
        assertEquals(ModelTarget.SCORE, model.labels().target());
        RefineClassifier backend = model.backend(true);
        assertInstanceOf(CompiledTreesBackend.class, backend);
        assertTrue(backend.predictsScore());

        Path second = dir.resolve("t.model");
        CliRun r = Hard.cli("train", arff.toString(), "-o", second.toString(), "--classifier", "boost", "--balance",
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
