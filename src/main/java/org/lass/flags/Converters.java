package org.lass.flags;

import java.util.function.Function;
import org.lass.features.FeatureSet;
import org.lass.features.LabelKind;
import org.lass.model.ModelTarget;
import org.lass.render.Backend;
import org.lass.training.Balance;
import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.TypeConversionException;

/**
 * picocli converters for lass's named values: each reads a name with the type's own
 * {@code parse}, so a bad name is a usage error carrying the type's message (which lists the
 * valid names), and help texts keep the lowercase names. Every front end's flag of these types
 * reads through these, so a bad value gets the same message from each.
 */
public final class Converters {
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

    /** {@code --policy}: a built-in policy, or a name only the preview takes ({@link PolicyName}). */
    public static final class Policy extends Named<PolicyName> {
        public Policy() {
            super(PolicyName::parse);
        }
    }

    public static final class Features extends Named<FeatureSet> {
        public Features() {
            super(FeatureSet::parse);
        }
    }

    public static final class Label extends Named<LabelKind> {
        public Label() {
            super(LabelKind::parse);
        }
    }

    public static final class TargetName extends Named<ModelTarget> {
        public TargetName() {
            super(ModelTarget::parse);
        }
    }

    public static final class BalanceName extends Named<Balance> {
        public BalanceName() {
            super(Balance::parse);
        }
    }

    public static final class BackendName extends Named<Backend> {
        public BackendName() {
            super(Backend::parse);
        }
    }
}
