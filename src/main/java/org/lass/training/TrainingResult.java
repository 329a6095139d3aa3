package org.lass.training;

import org.lass.model.ModelFile;

/** A trained model as saved, and the report written beside it. */
public record TrainingResult(ModelFile model, TrainingReport report) {
}
