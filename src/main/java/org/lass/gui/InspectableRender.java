package org.lass.gui;

import java.io.IOException;

import org.lass.features.FeatureSchema;
import org.lass.features.LabelRule;
import org.lass.model.ModelFile;
import org.lass.model.RefineClassifier;
import org.lass.render.RenderJob;
import org.lass.render.RenderResult;
import org.lass.render.Rendered;
import org.lass.sampling.LearnedPolicy;
import org.lass.sampling.Policies;
import org.lass.sampling.PolicyFactory;
import org.lass.sampling.SamplerSettings;

/**
 * A finished preview render as the inspector replays it: its scene, grid, and the policy (with its
 * model, when it has one) each bucket rendered with. Built by {@link PreviewRun} once a lass render
 * ran to its end; read through {@link PreviewRenderer#inspectable}.
 */
final class InspectableRender implements PixelInspector.Source {
    private final Rendered frame;
    private final SamplerSettings settings;
    private final String name;
    private final PolicyFactory factory;
    private final RefineClassifier classifier;
    private final FeatureSchema schema;
    private final LabelRule rule;

    private InspectableRender(Rendered frame, SamplerSettings settings, String name, PolicyFactory factory,
            RefineClassifier classifier, FeatureSchema schema, LabelRule rule) {
        this.frame = frame;
        this.settings = settings;
        this.name = name;
        this.factory = factory;
        this.classifier = classifier;
        this.schema = schema;
        this.rule = rule;
    }

    /**
     * The inspector's view of a render of {@code job}: a built-in policy with the job's label rule; a
     * model with the cutoff the result reports; a learning render with the policy its learning handed
     * the buckets (Sunflow's rule when it fell back) and the model it saved.
     */
    static InspectableRender of(Rendered rendered, RenderJob job, PreviewChoice choice, LearnPreview learn)
            throws IOException {
        LabelRule rule = job.labelRule();
        RenderResult.Session lass = rendered.render().lass();
        SamplerSettings settings = rendered.session().settings();
        org.lass.render.PolicyChoice p = job.policy();
        if (learn != null) {
            RenderResult.Learning learning = lass.learning();
            if (learning == null || learning.outcome() != RenderResult.Outcome.LEARNED
                    || learn.learnedFactory() == null) {
                String why = learning != null && learning.outcome() == RenderResult.Outcome.RULE_BY_MATCH
                        ? "the model was not cheaper" : "learning would not pay for itself";
                return new InspectableRender(rendered, settings, "Sunflow's contrast rule (" + why + ")",
                        learn.learnedFactory() != null ? learn.learnedFactory() : Policies.CONTRAST.factory(rule),
                        null, null, rule);
            }
            ModelFile model = rendered.learnedModel() != null ? rendered.learnedModel()
                    : p instanceof org.lass.render.PolicyChoice.Match m ? ModelFile.load(m.model()) : null;
            String name = choice.isLearn() ? "learned in the render (cutoff " + lass.cutoff()
                    + "; its learning patches end at full depth)" : choice.describe() + " (cutoff " + lass.cutoff() + ")";
            return new InspectableRender(rendered, settings, name, learn.learnedFactory(),
                    model == null ? null : model.backend(true), model == null ? null : model.schema(), rule);
        }
        if (p instanceof org.lass.render.PolicyChoice.Learned l) {
            ModelFile model = ModelFile.load(l.model());
            RefineClassifier backend = model.backend(true);
            PolicyFactory factory = LearnedPolicy.factory(model.schema(), backend, lass.cutoff(),
                    model.labels().levelScale(), model.labels().cutoffSpread());
            return new InspectableRender(rendered, settings, choice.describe() + " (cutoff " + lass.cutoff()
                    + ")", factory, backend, model.schema(), rule);
        }
        Policies builtIn = p instanceof org.lass.render.PolicyChoice.BuiltIn b ? b.policy() : Policies.CONTRAST;
        String name = builtIn == Policies.ORACLE ? "oracle (" + rule.kind().id() + " label, T " + rule.threshold()
                + ")" : choice.describe();
        return new InspectableRender(rendered, settings, name, builtIn.factory(rule), null, null, rule);
    }

    @Override
    public Rendered frame() {
        return frame;
    }

    @Override
    public SamplerSettings settings() {
        return settings;
    }

    @Override
    public PolicyFactory policy(int bx, int by) {
        return factory;
    }

    @Override
    public String policyName(int bx, int by) {
        return name;
    }

    @Override
    public RefineClassifier classifier(int bx, int by) {
        return classifier;
    }

    @Override
    public FeatureSchema schema(int bx, int by) {
        return schema;
    }

    @Override
    public LabelRule rule() {
        return rule;
    }
}
