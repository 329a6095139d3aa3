package org.lass.learning;

import org.lass.model.ModelFile;
import org.lass.model.RefineClassifier;
import org.lass.training.Trainer;

/**
 * What an {@link InRenderLearning} has learned so far, as the render reads it back: one immutable
 * snapshot ({@link InRenderLearning#outcome}), taken after the learning (or at any time: before it,
 * the fields hold their defaults).
 *
 * @param training the training, or null before it ended
 * @param model the learned model with the cutoff (and spread) it renders with, or null before training ended
 * @param backend the back end the model is queried through, or null
 * @param quality the quality match, or null (a fixed cutoff, a constant model, or before training ended)
 * @param target what a quality target chose, or null (no target, or before training ended)
 * @param ruleFallback whether the adaptive buckets render with the contrast rule: the model was not
 *     cheaper at its quality
 * @param cutoff the cutoff of the adaptive buckets: fixed, matched, or the default before training
 * @param slack the error the buckets may have over the rule's on the match patches
 * @param matchBuckets the patch grids the quality match kept (each about 200 kB at aa 0 2)
 * @param uninformative whether the match buckets could not set the cutoff: the rule made no error on
 *     them, so the model keeps the default cutoff
 * @param lostEarly whether a model of the first patches lost plainly and stopped the learning there
 * @param matchConfidence the confidence of the match reported: the point estimate's for a model of the
 *     first patches
 * @param heldOut whether the quality match ran on buckets the model was not trained on
 * @param keptMatch the match's patches, kept after the render for an animation's later frames, or null
 * @param aimedModel the model as a render to a quality searched it (its cutoff range), or null
 * @param storedCheck what a store hit's probe patches showed of the stored cutoff, or null (no check)
 */
public record LearningOutcome(Trainer.FixedTraining training, ModelFile model, RefineClassifier backend,
                              QualityMatch.Match quality, QualityTarget.Choice target, boolean ruleFallback,
                              double cutoff, double slack, int matchBuckets, boolean uninformative,
                              boolean lostEarly, double matchConfidence, boolean heldOut, long compileNanos,
                              long matchNanos, QualityMatch keptMatch, LearnedModel aimedModel,
                              StoredCutoff.Check storedCheck) {
}
