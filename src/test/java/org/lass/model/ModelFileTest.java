package org.lass.model;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import java.util.zip.ZipEntry;
import java.util.zip.ZipFile;
import java.util.zip.ZipOutputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import weka.classifiers.bayes.NaiveBayes;
import weka.classifiers.trees.J48;
import weka.core.Instances;
import weka.core.SerializationHelper;

class ModelFileTest {
    @TempDir
    Path dir;

    static ModelInfo info(FeatureSet set) {
        return ModelInfo.builder().featureSet(set).labelKind(LabelKind.MEAN).aaDepths(0, 2).threshold(0.1)
            .classifier(J48.class.getName(), "-C 0.25 -M 2").trainingScene("scenes/x.sc", "ab12")
            .instances(900L, 100L).wekaVersion(weka.core.Version.VERSION).createdAt("2025-01-01T00:00:00Z")
            .origin(Provenance.ORIGIN_TRAINED).build();
    }

    private static ModelFile trained(FeatureSet set) throws Exception {
        Instances data = SyntheticData.instances(set, 2000, 0.05, 7);
        J48 j48 = new J48();
        j48.buildClassifier(data);
        return ModelFile.of(j48, new Instances(data, 0), info(set));
    }

    @Test
    void saveAndLoadGiveIdenticalPredictions() throws Exception {
        ModelFile model = trained(FeatureSet.EXTENDED);
        Path file = dir.resolve("m.lassmodel");
        model.save(file);
        try (var files = Files.list(dir)) {
            assertEquals(List.of(file), files.toList(), "no temp file left behind");
        }
        ModelFile loaded = ModelFile.load(file);
        assertEquals(model.info(), loaded.info());
        assertEquals(file, loaded.path());
        RefineClassifier a = model.backend(false);
        RefineClassifier b = loaded.backend(false);
        RefineClassifier c = loaded.backend(true);
        assertInstanceOf(CompiledJ48Backend.class, c);
        assertInstanceOf(WekaBackend.class, b);
        Random random = new Random(3);
        for (int i = 0; i < 2000; i++) {
            double[] f = SyntheticData.features(FeatureSchema.of(FeatureSet.EXTENDED), random);
            double expected = a.probabilityOfRefine(f);
            assertEquals(expected, b.probabilityOfRefine(f), 0.0);
            assertEquals(expected, c.probabilityOfRefine(f), 0.0);
        }
        try (ZipFile zip = new ZipFile(file.toFile())) {
            String json = new String(zip.getInputStream(zip.getEntry("info.json")).readAllBytes(), StandardCharsets.UTF_8);
            assertTrue(json.contains("\"aaMaxDepth\": 2"), json);
        }
    }

    @Test
    void otherClassifiersUseTheWekaBackend() throws Exception {
        Instances data = SyntheticData.instances(FeatureSet.PAPER, 500, 0.05, 7);
        NaiveBayes nb = new NaiveBayes();
        nb.buildClassifier(data);
        ModelFile model = ModelFile.of(nb, data, info(FeatureSet.PAPER)).save(dir.resolve("nb.model"));
        assertInstanceOf(WekaBackend.class, ModelFile.load(model.path()).backend(true));
    }

    @Test
    void missingTruncatedAndRandomFilesAreRefusedClearly() throws Exception {
        ModelFileException missing = assertThrows(ModelFileException.class, () -> ModelFile.load(dir.resolve("nope.model")));
        assertTrue(missing.getMessage().startsWith("model file not found: "), missing.getMessage());

        Path good = trained(FeatureSet.PAPER).save(dir.resolve("good.model")).path();
        byte[] bytes = Files.readAllBytes(good);
        Path truncated = dir.resolve("truncated.model");
        Files.write(truncated, Arrays.copyOf(bytes, bytes.length / 2));
        ModelFileException t = assertThrows(ModelFileException.class, () -> ModelFile.load(truncated));
        assertTrue(t.getMessage().startsWith("not a lass model file: "), t.getMessage());

        Path random = dir.resolve("random.model");
        byte[] noise = new byte[5000];
        new Random(1).nextBytes(noise);
        Files.write(random, noise);
        ModelFileException r = assertThrows(ModelFileException.class, () -> ModelFile.load(random));
        assertTrue(r.getMessage().startsWith("not a lass model file: "), r.getMessage());

        Path empty = dir.resolve("empty.model");
        Files.write(empty, new byte[0]);
        assertThrows(ModelFileException.class, () -> ModelFile.load(empty));
    }

    /** Rewrites one entry of a good model file. */
    private Path withEntry(String name, String entry, byte[] content) throws Exception {
        Path good = trained(FeatureSet.PAPER).save(dir.resolve("base-" + name)).path();
        Path out = dir.resolve(name);
        try (ZipFile zip = new ZipFile(good.toFile()); OutputStream file = Files.newOutputStream(out);
             ZipOutputStream z = new ZipOutputStream(file)) {
            for (String e : List.of(ModelFile.ENTRY_INFO, ModelFile.ENTRY_HEADER, ModelFile.ENTRY_MODEL)) {
                z.putNextEntry(new ZipEntry(e));
                z.write(e.equals(entry) ? content : zip.getInputStream(zip.getEntry(e)).readAllBytes());
                z.closeEntry();
            }
        }
        return out;
    }

    @Test
    void badEntriesAreNamed() throws Exception {
        String headerNoClass = "@relation lass-nodes-paper\n" + String.join("",
            FeatureSchema.of(FeatureSet.PAPER).names().stream().map(n -> "@attribute " + n + " numeric\n").toList())
            + "@data\n";
        Path noClass = withEntry("noclass.model", ModelFile.ENTRY_HEADER, headerNoClass.getBytes(StandardCharsets.UTF_8));
        ModelFileException e1 = assertThrows(ModelFileException.class, () -> ModelFile.load(noClass));
        assertTrue(e1.getMessage().contains("lacks the class attribute 'refine'"), e1.getMessage());

        String extendedInfo = info(FeatureSet.EXTENDED).toJson();
        Path wrongSet = withEntry("wrongset.model", ModelFile.ENTRY_INFO, extendedInfo.getBytes(StandardCharsets.UTF_8));
        ModelFileException e2 = assertThrows(ModelFileException.class, () -> ModelFile.load(wrongSet));
        assertTrue(e2.getMessage().contains("does not fit the extended feature set"), e2.getMessage());

        String future = info(FeatureSet.PAPER).toJson().replace("\"formatVersion\": 1", "\"formatVersion\": 99");
        Path newer = withEntry("future.model", ModelFile.ENTRY_INFO, future.getBytes(StandardCharsets.UTF_8));
        ModelFileException e3 = assertThrows(ModelFileException.class, () -> ModelFile.load(newer));
        assertTrue(e3.getMessage().contains("format version 99"), e3.getMessage());

        Path badSer = withEntry("badser.model", ModelFile.ENTRY_MODEL, new byte[] {1, 2, 3});
        ModelFileException e4 = assertThrows(ModelFileException.class, () -> ModelFile.load(badSer));
        assertTrue(e4.getMessage().contains("cannot read model.ser"), e4.getMessage());

        Path badJson = withEntry("badjson.model", ModelFile.ENTRY_INFO, "{".getBytes(StandardCharsets.UTF_8));
        assertTrue(assertThrows(ModelFileException.class, () -> ModelFile.load(badJson)).getMessage().contains("bad info.json"));
    }

    @Test
    void oversizedAndZipBombEntriesAreRefused() throws Exception {
        // 2 MiB of spaces deflate to a few kilobytes; the zip declares the true size.
        byte[] big = new byte[(int) ModelFile.MAX_INFO_BYTES * 2];
        Arrays.fill(big, (byte) ' ');
        Path declared = withEntry("big-info.model", ModelFile.ENTRY_INFO, big);
        ModelFileException e1 = assertThrows(ModelFileException.class, () -> ModelFile.load(declared));
        assertEquals("refused model file " + declared + ": its entry info.json inflates past " + ModelFile.MAX_INFO_BYTES
            + " bytes, more than a lass model holds", e1.getMessage());

        // The same entry with a central directory that claims 10 bytes: refused while inflating.
        byte[] header = new byte[(int) ModelFile.MAX_HEADER_BYTES + 1];
        Arrays.fill(header, (byte) '%');
        Path lying = withEntry("lying-header.model", ModelFile.ENTRY_HEADER, header);
        byte[] zip = Files.readAllBytes(lying);
        int patched = 0;
        for (int i = 0; i + 46 < zip.length; i++) {
            if (zip[i] == 0x50 && zip[i + 1] == 0x4b && zip[i + 2] == 1 && zip[i + 3] == 2) {
                int nameLength = (zip[i + 28] & 0xff) | (zip[i + 29] & 0xff) << 8;
                String name = new String(zip, i + 46, nameLength, StandardCharsets.UTF_8);
                if (name.equals(ModelFile.ENTRY_HEADER)) {
                    zip[i + 24] = 10;
                    zip[i + 25] = 0;
                    zip[i + 26] = 0;
                    zip[i + 27] = 0;
                    patched++;
                }
            }
        }
        assertEquals(1, patched);
        Files.write(lying, zip);
        try (ZipFile z = new ZipFile(lying.toFile())) {
            assertEquals(10, z.getEntry(ModelFile.ENTRY_HEADER).getSize(), "the central directory lies");
        }
        ModelFileException e2 = assertThrows(ModelFileException.class, () -> ModelFile.load(lying));
        assertEquals("refused model file " + lying + ": its entry header.arff inflates past " + ModelFile.MAX_HEADER_BYTES
            + " bytes, more than a lass model holds", e2.getMessage());
    }

    @Test
    void checkFitsNamesEveryMismatch() throws Exception {
        ModelFile model = trained(FeatureSet.PAPER).save(dir.resolve("fit.model"));
        model.checkFits(0, 2, FeatureSet.PAPER, LabelKind.MEAN, 0.1);
        model.checkFits(0, 2, FeatureSet.PAPER, null, null);
        ModelMismatchException e = assertThrows(ModelMismatchException.class,
            () -> model.checkFits(1, 3, FeatureSet.EXTENDED, LabelKind.MSE, 0.02));
        assertEquals(5, e.mismatches().size(), e.getMessage());
        assertTrue(e.getMessage().contains("model was trained at aa depth 2, render uses depth 3"), e.getMessage());
        assertTrue(e.getMessage().contains("paper feature set, render uses extended"), e.getMessage());
        assertTrue(e.getMessage().contains("fit.model"), e.getMessage());
    }

    @Test
    void ofRefusesHeadersThatDoNotFit() throws Exception {
        Instances data = SyntheticData.instances(FeatureSet.PAPER, 100, 0.05, 7);
        J48 j48 = new J48();
        j48.buildClassifier(data);
        assertThrows(IllegalArgumentException.class, () -> ModelFile.of(j48, data, info(FeatureSet.EXTENDED)));
        assertThrows(IllegalArgumentException.class, () -> ModelFile.of(j48, data, ModelInfo.builder().build()));
    }

    @Test
    void saveToMissingFolderFailsClearly() throws Exception {
        IOException e = assertThrows(IOException.class, () -> trained(FeatureSet.PAPER).save(dir.resolve("no/such/m.model")));
        assertTrue(e.getMessage().contains("does not exist"), e.getMessage());
    }

    @Test
    void importsAModelSavedTheWekaExplorerWay() throws Exception {
        Instances data = SyntheticData.instances(FeatureSet.PAPER, 1000, 0.05, 5);
        Path arff = dir.resolve("train.arff");
        Files.writeString(arff, "% lass-info: " + ModelInfo.builder().featureSet(FeatureSet.PAPER)
            .aaDepths(0, 2).threshold(0.1).labelKind(LabelKind.MEAN).build().toCompactJson() + "\n" + data);
        J48 j48 = new J48();
        j48.buildClassifier(data);
        Path weka = dir.resolve("explorer.model");
        SerializationHelper.writeAll(weka.toString(), new Object[] {j48, new Instances(data, 0)});
        ModelFile imported = ModelFile.importWekaModel(weka, arff);
        assertEquals(Provenance.ORIGIN_IMPORTED, imported.info().provenance().origin());
        assertEquals(Integer.valueOf(2), imported.info().labels().aaMaxDepth());
        long yes = data.stream().filter(x -> x.classValue() == 1).count();
        assertEquals(Long.valueOf(yes), imported.info().provenance().instancesYes());
        assertTrue(imported.info().unknownFields().contains("trainingScene"));
        assertFalse(imported.info().unknownFields().contains("featureSet"));
        imported.save(dir.resolve("imported.model"));
        RefineClassifier back = ModelFile.load(dir.resolve("imported.model")).backend(true);
        WekaBackend reference = new WekaBackend(j48, new Instances(data, 0));
        Random random = new Random(2);
        for (int i = 0; i < 500; i++) {
            double[] f = SyntheticData.features(FeatureSchema.of(FeatureSet.PAPER), random);
            assertEquals(reference.probabilityOfRefine(f), back.probabilityOfRefine(f), 0.0);
        }

        Instances extended = SyntheticData.instances(FeatureSet.EXTENDED, 200, 0.05, 5);
        J48 other = new J48();
        other.buildClassifier(extended);
        Path otherWeka = dir.resolve("other.model");
        SerializationHelper.writeAll(otherWeka.toString(), new Object[] {other, new Instances(extended, 0)});
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> ModelFile.importWekaModel(otherWeka, arff));
        assertTrue(e.getMessage().contains("was not trained on a lass paper ARFF"), e.getMessage());
        Path notWeka = dir.resolve("junk.model");
        Files.writeString(notWeka, "junk");
        assertThrows(ModelFileException.class, () -> ModelFile.importWekaModel(notWeka, arff));
    }
}
