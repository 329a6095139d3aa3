package org.lass.model;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.lass.features.FeatureSchema;
import org.lass.features.FeatureSet;
import weka.core.Attribute;
import weka.core.Instances;

class WekaSchemaTest {
    @ParameterizedTest
    @EnumSource(FeatureSet.class)
    void headerFollowsTheSchema(FeatureSet set) {
        FeatureSchema schema = FeatureSchema.of(set);
        Instances h = WekaSchema.header(schema);
        assertEquals(0, h.numInstances());
        assertEquals(schema.relationName(), h.relationName());
        assertEquals(schema.size() + 1, h.numAttributes());
        for (int i = 0; i < schema.size(); i++) {
            assertEquals(schema.names().get(i), h.attribute(i).name());
            assertTrue(h.attribute(i).isNumeric());
        }
        assertEquals(schema.size(), h.classIndex());
        assertEquals("no", h.classAttribute().value(0));
        assertEquals("yes", h.classAttribute().value(1));
        assertNull(WekaSchema.firstMismatch(h, schema));
        assertEquals(set, WekaSchema.featureSetOf(h));
    }

    private static Instances build(List<Attribute> attributes) {
        return new Instances("x", new ArrayList<>(attributes), 0);
    }

    @Test
    void mismatchesAreNamed() {
        FeatureSchema paper = FeatureSchema.of(FeatureSet.PAPER);
        Instances extended = WekaSchema.header(FeatureSchema.of(FeatureSet.EXTENDED));
        assertTrue(WekaSchema.firstMismatch(extended, paper).contains("is 'same_instance', expected the class attribute"));
        assertTrue(WekaSchema.firstMismatch(WekaSchema.header(paper), FeatureSchema.of(FeatureSet.EXTENDED))
            .contains("attribute 14 is 'refine', the extended feature set expects 'same_instance'"));

        List<Attribute> noClass = new ArrayList<>();
        paper.names().forEach(n -> noClass.add(new Attribute(n)));
        assertTrue(WekaSchema.firstMismatch(build(noClass), paper).contains("lacks the class attribute 'refine'"));

        List<Attribute> swapped = new ArrayList<>(noClass);
        swapped.set(1, new Attribute("c00_g"));
        swapped.set(2, new Attribute("c00_r"));
        swapped.add(new Attribute("refine", List.of("no", "yes")));
        assertEquals("attribute 2 is 'c00_g', the paper feature set expects 'c00_r'",
            WekaSchema.firstMismatch(build(swapped), paper));

        List<Attribute> badClass = new ArrayList<>(noClass);
        badClass.add(new Attribute("refine", List.of("yes", "no")));
        assertTrue(WekaSchema.firstMismatch(build(badClass), paper).contains("must be nominal {no,yes}, found nominal {yes,no}"));

        List<Attribute> nominalFeature = new ArrayList<>(noClass);
        nominalFeature.set(0, new Attribute("level", List.of("0", "1")));
        nominalFeature.add(new Attribute("refine", List.of("no", "yes")));
        assertTrue(WekaSchema.firstMismatch(build(nominalFeature), paper).contains("'level' is nominal, expected numeric"));

        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> WekaSchema.check(build(noClass), paper));
        assertTrue(e.getMessage().startsWith("Weka header does not fit the paper feature set"), e.getMessage());
    }

    @Test
    void relationNamesIdentifyTheFeatureSet() {
        assertEquals(FeatureSet.PAPER, WekaSchema.featureSetOfRelation("lass-nodes-paper"));
        assertEquals(FeatureSet.EXTENDED, WekaSchema.featureSetOfRelation("lass-nodes-extended-weka.filters.X"));
        assertNull(WekaSchema.featureSetOfRelation("iris"));
    }
}
