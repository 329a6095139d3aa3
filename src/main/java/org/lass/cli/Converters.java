package org.lass.cli;

import java.util.function.Function;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.model.ModelTarget;
import org.lass.render.Backend;
import org.lass.sampling.Policies;
import org.lass.training.Balance;
import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.TypeConversionException;

/**
 * picocli converters for lass's named values: each reads a name with the type's own
 * {@code parse}, so a bad name is a usage error carrying the type's message (which lists the
 * valid names), and help texts keep the lowercase names.
 */
final class Converters {
    private Converters() {
    }

    private abstract static class Named<T> implements ITypeConverter<T> {
        private final Function<String, T> parse;

        Named(Function<String, T> parse) {
            this.parse = parse;
        }

        @Override
        public T convert(String value) {
            try {
                return parse.apply(value);
            } catch (IllegalArgumentException e) {
                throw new TypeConversionException(e.getMessage());
            }
        }
    }

    static final class Policy extends Named<Policies> {
        Policy() {
            super(Policies::parse);
        }
    }

    static final class Features extends Named<FeatureSet> {
        Features() {
            super(FeatureSet::parse);
        }
    }

    static final class Label extends Named<LabelKind> {
        Label() {
            super(LabelKind::parse);
        }
    }

    static final class Target extends Named<ModelTarget> {
        Target() {
            super(ModelTarget::parse);
        }
    }

    static final class BalanceName extends Named<Balance> {
        BalanceName() {
            super(Balance::parse);
        }
    }

    static final class BackendName extends Named<Backend> {
        BackendName() {
            super(Backend::parse);
        }
    }
}
