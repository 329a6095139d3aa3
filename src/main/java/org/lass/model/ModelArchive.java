package org.lass.model;

import static org.lass.model.ModelFile.ENTRY_HEADER;
import static org.lass.model.ModelFile.ENTRY_INFO;
import static org.lass.model.ModelFile.ENTRY_MODEL;
import static org.lass.model.ModelFile.MAX_HEADER_BYTES;
import static org.lass.model.ModelFile.MAX_INFO_BYTES;
import static org.lass.model.ModelFile.MAX_MODEL_BYTES;

import java.io.BufferedInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.ObjectOutputStream;
import java.io.StringReader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.zip.ZipEntry;
import java.util.zip.ZipException;
import java.util.zip.ZipFile;
import java.util.zip.ZipOutputStream;
import org.lass.features.FeatureSchema;
import org.lass.io.AtomicFile;
import weka.classifiers.Classifier;
import weka.core.Instances;

/**
 * The file format of a {@link ModelFile}: a zip of {@value ModelFile#ENTRY_INFO},
 * {@value ModelFile#ENTRY_HEADER} and {@value ModelFile#ENTRY_MODEL}, written atomically and read
 * with every entry bounded in size and the classifier deserialized through {@link SafeObjects}.
 */
final class ModelArchive {
    /** What a model file holds. */
    record Contents(Classifier classifier, Instances header, ModelInfo info) {
    }

    private ModelArchive() {
    }

    /** Writes the three entries atomically (temp file in the same folder, then a rename). */
    static void write(Path target, Classifier classifier, Instances header, ModelInfo info) throws IOException {
        AtomicFile.write(target, "model", file -> {
            try (ZipOutputStream zip = new ZipOutputStream(file)) {
                zip.putNextEntry(new ZipEntry(ENTRY_INFO));
                zip.write((info.toJson() + "\n").getBytes(StandardCharsets.UTF_8));
                zip.closeEntry();
                zip.putNextEntry(new ZipEntry(ENTRY_HEADER));
                zip.write(header.toString().getBytes(StandardCharsets.UTF_8));
                zip.closeEntry();
                zip.putNextEntry(new ZipEntry(ENTRY_MODEL));
                ByteArrayOutputStream bytes = new ByteArrayOutputStream();
                try (ObjectOutputStream out = new ObjectOutputStream(bytes)) {
                    out.writeObject(classifier);
                }
                bytes.writeTo(zip);
                zip.closeEntry();
            }
        });
    }

    /** Reads and checks a model file; see {@link ModelFile#load}. */
    static Contents read(Path file) throws ModelFileException {
        if (!Files.exists(file)) {
            throw new ModelFileException("model file not found: " + file);
        }
        if (!Files.isRegularFile(file)) {
            throw new ModelFileException("model path is not a file: " + file);
        }
        try (ZipFile zip = new ZipFile(file.toFile())) {
            ZipEntry infoEntry = zip.getEntry(ENTRY_INFO);
            ZipEntry headerEntry = zip.getEntry(ENTRY_HEADER);
            ZipEntry modelEntry = zip.getEntry(ENTRY_MODEL);
            if (infoEntry == null || headerEntry == null || modelEntry == null) {
                throw notAModel(file, "a zip without "
                    + ENTRY_INFO + ", " + ENTRY_HEADER + " and " + ENTRY_MODEL);
            }
            ModelInfo info;
            try {
                info = ModelInfo.fromJson(readText(file, zip, infoEntry, MAX_INFO_BYTES));
            } catch (IllegalArgumentException e) {
                throw notAModel(file, "bad " + ENTRY_INFO + ": " + e.getMessage());
            }
            if (info.formatVersion() != ModelInfo.FORMAT_VERSION) {
                throw new ModelFileException("model file " + file + " has format version " + info.formatVersion()
                    + ", this lass reads version " + ModelInfo.FORMAT_VERSION);
            }
            if (info.labels().featureSet() == null) {
                throw new ModelFileException("model file " + file + " does not name its feature set");
            }
            Instances header;
            try {
                header = new Instances(new StringReader(readText(file, zip, headerEntry, MAX_HEADER_BYTES)));
            } catch (ModelFileException e) {
                throw e;
            } catch (IOException | RuntimeException e) {
                throw notAModel(file, "bad " + ENTRY_HEADER + ": " + e.getMessage());
            }
            String mismatch = WekaSchema.firstMismatch(header, FeatureSchema.of(info.labels().featureSet()));
            if (mismatch != null) {
                throw new ModelFileException("model file " + file + ": header does not fit the "
                    + info.labels().featureSet().id() + " feature set: " + mismatch);
            }
            header.setClassIndex(header.numAttributes() - 1);
            try {
                info = ModelFile.withTarget(info, header, "model file " + file);
            } catch (IllegalArgumentException e) {
                throw new ModelFileException(e.getMessage());
            }
            Object model;
            try (InputStream in = bounded(file, zip, modelEntry, MAX_MODEL_BYTES)) {
                model = SafeObjects.readOne(new BufferedInputStream(in));
            } catch (ModelFileException e) {
                throw e;
            } catch (SafeObjects.RefusedClassException e) {
                throw refused(file, ENTRY_MODEL + " names class "
                    + e.classname + ", which a lass model does not need (only Weka's classes and Java collections"
                    + " are read)");
            } catch (java.io.InvalidClassException e) {
                throw refused(file, ENTRY_MODEL + " exceeds the limits"
                    + " of a model (" + e.getMessage() + ")");
            } catch (IOException | ClassNotFoundException | RuntimeException e) {
                throw notAModel(file, "cannot read " + ENTRY_MODEL + ": " + e);
            }
            if (!(model instanceof Classifier c)) {
                throw notAModel(file, ENTRY_MODEL + " holds "
                    + model.getClass().getName() + ", not a Weka classifier");
            }
            return new Contents(c, header, info);
        } catch (ZipException e) {
            throw notAModel(file, "not a readable zip: " + e.getMessage());
        } catch (ModelFileException e) {
            throw e;
        } catch (IOException e) {
            throw new ModelFileException("cannot read model file " + file + ": " + e.getMessage(), e);
        }
    }

    private static String readText(Path file, ZipFile zip, ZipEntry entry, long limit) throws IOException {
        try (InputStream in = bounded(file, zip, entry, limit)) {
            return new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
    }

    /**
     * The entry's bytes, refused past {@code limit} uncompressed bytes: by the size the zip
     * declares, and again while reading (a declared size can lie; a zip bomb inflates far past it).
     */
    private static InputStream bounded(Path file, ZipFile zip, ZipEntry entry, long limit) throws IOException {
        if (entry.getSize() > limit) {
            throw tooLarge(file, entry, limit);
        }
        InputStream in = zip.getInputStream(entry);
        return new java.io.FilterInputStream(in) {
            private long read;

            @Override
            public int read() throws IOException {
                int b = super.read();
                if (b >= 0) {
                    count(1);
                }
                return b;
            }

            @Override
            public int read(byte[] buffer, int offset, int length) throws IOException {
                int n = super.read(buffer, offset, length);
                if (n > 0) {
                    count(n);
                }
                return n;
            }

            @Override
            public long skip(long n) throws IOException {
                long skipped = super.skip(n);
                count(skipped);
                return skipped;
            }

            private void count(long n) throws ModelFileException {
                read += n;
                if (read > limit) {
                    throw tooLarge(file, entry, limit);
                }
            }
        };
    }

    /** The one wording of a file that is not a lass model, with what is wrong with it. */
    private static ModelFileException notAModel(Path file, String why) {
        return new ModelFileException("not a lass model file: " + file + " (" + why + ")");
    }

    /** The one wording of a model file refused for what it holds (a class or a size beyond a model's). */
    private static ModelFileException refused(Path file, String why) {
        return new ModelFileException("refused model file " + file + ": " + why);
    }

    private static ModelFileException tooLarge(Path file, ZipEntry entry, long limit) {
        return refused(file, "its entry " + entry.getName()
            + " inflates past " + limit + " bytes, more than a lass model holds");
    }

}
