package org.lass.training;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.zip.GZIPInputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.model.ArffInfo;
import org.lass.model.ModelInfo;
import org.lass.model.SyntheticData;
import weka.core.Instance;
import weka.core.Instances;
import weka.core.converters.ArffLoader;

class ArffStreamWriterTest {
    @TempDir
    Path dir;

    @ParameterizedTest
    @CsvSource({"PAPER, nodes.arff", "EXTENDED, nodes.arff.gz"})
    void wekaReadsBackExactlyWhatWasWritten(FeatureSet set, String name) throws Exception {
        FeatureSchema schema = FeatureSchema.of(set);
        Path file = dir.resolve(name);
        Random random = new Random(4);
        List<double[]> rows = new ArrayList<>();
        List<Boolean> labels = new ArrayList<>();
        ModelInfo info = ModelInfo.builder().labelKind(LabelKind.MSE).aaDepths(0, 2).threshold(0.02).build();
        try (ArffStreamWriter w = new ArffStreamWriter(file, schema, info)) {
            for (int i = 0; i < 500; i++) {
                double[] f = SyntheticData.features(schema, random);
                f[1] = i == 0 ? 1e-7 : f[1];            // exponent notation
                f[2] = i == 1 ? -0.0 : f[2];
                f[3] = i == 2 ? 1.0 / 3 : f[3];          // a full double
                boolean refine = SyntheticData.refine(f, 0, random);
                w.write(f, refine);
                rows.add(f);
                labels.add(refine);
            }
            assertFalse(Files.exists(file), "the file appears only on close");
            assertEquals(500, w.count());
        }
        try (var files = Files.list(dir)) {
            assertEquals(List.of(file), files.toList());
        }
        ArffLoader loader = new ArffLoader();
        try (InputStream in = name.endsWith(".gz") ? new GZIPInputStream(Files.newInputStream(file)) : Files.newInputStream(file)) {
            loader.setSource(in);
            Instances header = loader.getStructure();
            assertEquals(schema.relationName(), header.relationName());
            assertEquals(schema.size() + 1, header.numAttributes());
            for (int i = 0; i < schema.size(); i++) {
                assertEquals(schema.names().get(i), header.attribute(i).name());
                assertTrue(header.attribute(i).isNumeric());
            }
            assertEquals("refine", header.attribute(schema.size()).name());
            assertEquals("no", header.attribute(schema.size()).value(0));
            assertEquals("yes", header.attribute(schema.size()).value(1));
            header.setClassIndex(schema.size());
            Instance row;
            int n = 0;
            while ((row = loader.getNextInstance(header)) != null) {
                for (int k = 0; k < schema.size(); k++) {
                    assertEquals(rows.get(n)[k] == 0 ? 0.0 : rows.get(n)[k], row.value(k), 0.0, "row " + n + " feature " + k);
                }
                assertEquals(labels.get(n) ? 1.0 : 0.0, row.classValue());
                n++;
            }
            assertEquals(500, n);
        }
        ModelInfo back = ArffInfo.read(file);
        assertEquals(set, back.labels().featureSet());
        assertEquals(LabelKind.MSE, back.labels().labelKind());
        assertEquals(Integer.valueOf(2), back.labels().aaMaxDepth());
    }

    @Test
    void countsPerClass() throws Exception {
        try (ArffStreamWriter w = new ArffStreamWriter(dir.resolve("c.arff"), FeatureSchema.of(FeatureSet.PAPER))) {
            double[] f = new double[13];
            w.write(f, true);
            w.write(f, false);
            w.write(f, false);
            assertEquals(1, w.countYes());
            assertEquals(2, w.countNo());
        }
        assertEquals(null, ArffInfo.read(dir.resolve("c.arff")));
    }

    @Test
    void abortLeavesNothingBehind() throws Exception {
        Path file = dir.resolve("a.arff.gz");
        ArffStreamWriter w = new ArffStreamWriter(file, FeatureSchema.of(FeatureSet.PAPER));
        w.write(new double[13], true);
        w.abort();
        w.close();
        try (var files = Files.list(dir)) {
            assertEquals(0, files.count());
        }
        assertThrows(IllegalStateException.class, () -> w.write(new double[13], true));
    }

    @Test
    void abortKeepsAnEarlierFile() throws Exception {
        Path file = dir.resolve("keep.arff");
        Files.writeString(file, "old");
        ArffStreamWriter w = new ArffStreamWriter(file, FeatureSchema.of(FeatureSet.PAPER));
        w.abort();
        assertEquals("old", Files.readString(file));
    }

    @Test
    void badInputIsRefusedClearly() throws Exception {
        IOException missing = assertThrows(IOException.class,
            () -> new ArffStreamWriter(dir.resolve("no/such/x.arff"), FeatureSchema.of(FeatureSet.PAPER)));
        assertTrue(missing.getMessage().contains("does not exist"), missing.getMessage());
        IOException folder = assertThrows(IOException.class, () -> new ArffStreamWriter(dir, FeatureSchema.of(FeatureSet.PAPER)));
        assertTrue(folder.getMessage().contains("is a folder"), folder.getMessage());
        Path ro = Files.createDirectory(dir.resolve("ro"));
        if (ro.toFile().setWritable(false) && !Files.isWritable(ro)) {
            IOException denied = assertThrows(IOException.class,
                () -> new ArffStreamWriter(ro.resolve("x.arff"), FeatureSchema.of(FeatureSet.PAPER)));
            assertTrue(denied.getMessage().startsWith("cannot write ARFF "), denied.getMessage());
        }
        ro.toFile().setWritable(true);
        try (ArffStreamWriter w = new ArffStreamWriter(dir.resolve("b.arff"), FeatureSchema.of(FeatureSet.PAPER))) {
            assertThrows(IllegalArgumentException.class, () -> w.write(new double[12], true));
            double[] nan = new double[13];
            nan[4] = Double.NaN;
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> w.write(nan, true));
            assertTrue(e.getMessage().contains("c01_r"), e.getMessage());
        }
    }
}
