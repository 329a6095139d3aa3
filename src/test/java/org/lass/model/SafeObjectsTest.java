package org.lass.model;

import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.ObjectOutputStream;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.zip.ZipEntry;
import java.util.zip.ZipFile;
import java.util.zip.ZipOutputStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Model files are read through an allow-list: a class a model does not need is refused by name. */
class SafeObjectsTest {
    @TempDir
    Path folder;

    private static byte[] serialize(Object o) throws IOException {
        ByteArrayOutputStream bytes = new ByteArrayOutputStream();
        try (ObjectOutputStream out = new ObjectOutputStream(bytes)) {
            out.writeObject(o);
        }
        return bytes.toByteArray();
    }

    @Test
    void wekaClassesAndCollectionsAreRead() throws Exception {
        weka.classifiers.trees.J48 j48 = new weka.classifiers.trees.J48();
        List<Object> list = new ArrayList<>(List.of(1, 2.5, "x", new double[] {1, 2}, j48));
        Object back = SafeObjects.readOne(new ByteArrayInputStream(serialize(list)));
        assertInstanceOf(List.class, back);
    }

    @Test
    void otherClassesAreRefusedByName() throws Exception {
        // java.net.URI and a class of java.util.concurrent are serializable, and not needed by a model.
        SafeObjects.RefusedClassException refused = assertThrows(SafeObjects.RefusedClassException.class,
            () -> SafeObjects.readOne(new ByteArrayInputStream(serialize(java.net.URI.create("http://example.invalid/")))));
        assertTrue(refused.classname.equals("java.net.URI"), refused.classname);
        List<Object> nested = new ArrayList<>(List.of("ok", new java.util.concurrent.atomic.AtomicLong(3)));
        assertThrows(SafeObjects.RefusedClassException.class,
            () -> SafeObjects.readOne(new ByteArrayInputStream(serialize(nested))));
    }

    @Test
    void aModelFileNamingAForeignClassFailsInOneLine() throws Exception {
        // A real model file with its classifier entry swapped for a foreign object.
        Path good = folder.resolve("good.model");
        Path bad = folder.resolve("bad.model");
        ModelFile.of(new ConstantClassifier(0), header(), ModelInfo.builder()
            .featureSet(org.lass.features.FeatureSet.PAPER).build()).save(good);
        try (ZipFile in = new ZipFile(good.toFile()); OutputStream file = Files.newOutputStream(bad);
             ZipOutputStream out = new ZipOutputStream(file)) {
            for (ZipEntry e : java.util.Collections.list(in.entries())) {
                out.putNextEntry(new ZipEntry(e.getName()));
                if (e.getName().equals(ModelFile.ENTRY_MODEL)) {
                    out.write(serialize(java.net.URI.create("file:///etc/passwd")));
                } else {
                    out.write(in.getInputStream(e).readAllBytes());
                }
                out.closeEntry();
            }
        }
        ModelFile.load(good);
        ModelFileException e = assertThrows(ModelFileException.class, () -> ModelFile.load(bad));
        assertTrue(e.getMessage().contains("java.net.URI") && !e.getMessage().contains("\n"), e.getMessage());
    }

    private static weka.core.Instances header() {
        org.lass.features.FeatureSchema schema = org.lass.features.FeatureSchema.of(org.lass.features.FeatureSet.PAPER);
        ArrayList<weka.core.Attribute> attributes = new ArrayList<>();
        for (String n : schema.names()) {
            attributes.add(new weka.core.Attribute(n));
        }
        attributes.add(new weka.core.Attribute("refine", List.of("no", "yes")));
        weka.core.Instances h = new weka.core.Instances(schema.relationName(), attributes, 0);
        h.setClassIndex(h.numAttributes() - 1);
        return h;
    }
}
