package org.lass.render;

import java.util.List;
import java.util.Objects;

/**
 * How {@code lass spark} rendered one frame: where, in how many tasks, on which executors, what
 * Spark retried, and the time of each stage.
 *
 * @param master the Spark master URL
 * @param policy lass's policy name of the tasks' sampler, as the summary shows it
 * @param executors the executors whose tasks' results were used, sorted by {@link Executor#name()}
 * @param tasks the frame's tasks and buckets
 * @param shipped what was shipped with the job, or null with {@code --shared-fs}
 * @param stages the time of each stage of the frame
 * @param learning the driver's learning and the buckets' stage of a {@code --learn} render, or null
 * @param failedAttempts task attempts of the frame that failed and that Spark retried
 * @param firstFailedAttempt the first of those, or null when none failed
 * @param stored the model store's entry the driver used or wrote ({@code --store}), as a local render's
 *     {@link RenderResult.Session#stored}; null without a store
 */
public record SparkResult(String master, String policy, List<Executor> executors, Tasks tasks, Shipped shipped,
                          Stages stages, DriverLearning learning, int failedAttempts, FailedAttempt firstFailedAttempt,
                          RenderResult.Stored stored) {
    /** A render without a model store. */
    public SparkResult(String master, String policy, List<Executor> executors, Tasks tasks, Shipped shipped,
                       Stages stages, DriverLearning learning, int failedAttempts, FailedAttempt firstFailedAttempt) {
        this(master, policy, executors, tasks, shipped, stages, learning, failedAttempts, firstFailedAttempt, null);
    }

    public SparkResult {
        Objects.requireNonNull(master, "master");
        Objects.requireNonNull(policy, "policy");
        executors = List.copyOf(executors);
        Objects.requireNonNull(tasks, "tasks");
        Objects.requireNonNull(stages, "stages");
        if (failedAttempts < 0 || (failedAttempts == 0) != (firstFailedAttempt == null)) {
            throw new IllegalArgumentException(failedAttempts + " failed attempts, first " + firstFailedAttempt);
        }
    }

    /** A Spark executor: its id ({@code driver} in local mode) and host. */
    public record Executor(String id, String host) {
        public Executor {
            Objects.requireNonNull(id, "id");
            Objects.requireNonNull(host, "host");
        }

        /** {@code id@host}, as the summary names it. */
        public String name() {
            return id + "@" + host;
        }
    }

    /**
     * A frame's tasks.
     *
     * @param count tasks
     * @param buckets the frame's buckets, over all tasks
     * @param bucketsX buckets per row
     * @param bucketsY buckets per column
     * @param bucketSize a bucket's side in pixels
     */
    public record Tasks(int count, int buckets, int bucketsX, int bucketsY, int bucketSize) {
    }

    /**
     * What was shipped to the executors with the job.
     *
     * @param sceneFiles files of the scene's folder
     * @param sceneBytes their size in bytes
     * @param modelBytes the model file's size, or null without a model
     */
    public record Shipped(int sceneFiles, long sceneBytes, Long modelBytes) {
    }

    /**
     * The time of each stage of a frame on Spark, in seconds. The first frame pays for the checks
     * and Spark's start-up; later frames of {@code -anim} only for their own plan (start-up 0).
     *
     * @param checks checking the flags and the scene on the driver (later frames: planning the frame)
     * @param sparkStartup starting Spark's context
     * @param executors waiting for a first executor on a cluster master (0 in local mode)
     * @param render the frame's Spark jobs, from the driver's side
     * @param taskLoading time the tasks spent loading the scene, summed over tasks
     * @param taskRendering time the tasks spent rendering, summed over tasks
     * @param assemble assembling the image on the driver and writing it
     */
    public record Stages(double checks, double sparkStartup, double executors, double render, double taskLoading,
                         double taskRendering, double assemble) {
    }

    /**
     * A {@code --learn} render on Spark: the driver's learning, then one stage of every bucket.
     *
     * @param seconds the driver's learning time, its patches included
     * @param patches the full-depth patches the driver traced (each task traces those in its buckets again)
     * @param outcome what the buckets rendered with
     * @param classifier the learned model's classifier and options, or null when no model was trained
     * @param cutoff the cutoff the buckets refine at (meaningful when the outcome is {@code LEARNED})
     * @param buckets buckets rendered in the buckets' stage (over all waves of a render to a quality)
     * @param tasks tasks of that stage (of all waves)
     * @param bucketSeconds that stage's time (of all waves)
     * @param waves a render to a quality's waves, a stage each, in order (empty without {@code --quality})
     * @param quality a render to a quality's target and its probes' estimate, as a local render gives it, or null
     */
    public record DriverLearning(double seconds, int patches, RenderResult.Outcome outcome, String classifier, double cutoff,
                                 int buckets, int tasks, double bucketSeconds, List<Wave> waves, RenderResult.Quality quality) {
        /** A {@code --learn} render's (no waves, no quality target). */
        public DriverLearning(double seconds, int patches, RenderResult.Outcome outcome, String classifier, double cutoff,
                              int buckets, int tasks, double bucketSeconds) {
            this(seconds, patches, outcome, classifier, cutoff, buckets, tasks, bucketSeconds, List.of(), null);
        }

        public DriverLearning {
            Objects.requireNonNull(outcome, "outcome");
            waves = List.copyOf(waves);
            if ((classifier == null) != (outcome == RenderResult.Outcome.RULE_BY_PROBE)) {
                throw new IllegalArgumentException("a classifier exactly when a model was trained: " + outcome + ", "
                    + classifier);
            }
        }
    }

    /**
     * One wave of a render to a quality on Spark: a stage of its own, whose policy the driver set from
     * the probes of the waves before it.
     *
     * @param wave the wave's number, from 1
     * @param policy what rendered it ({@code cutoff 0.4219}, {@code contrast 0.05 x 0.25}, {@code full depth})
     * @param buckets its buckets
     * @param tasks its tasks
     * @param seconds the stage's time
     */
    public record Wave(int wave, String policy, int buckets, int tasks, double seconds) {
        public Wave {
            Objects.requireNonNull(policy, "policy");
        }
    }

    /**
     * A task attempt that failed.
     *
     * @param task the task's index in its stage
     * @param attempt the attempt's number (0 for the first)
     * @param executor the id of the executor it ran on
     * @param reason Spark's reason, on one line
     */
    public record FailedAttempt(int task, int attempt, String executor, String reason) {
        /** {@code task T attempt A on executor E: reason}, as the summary names it. */
        public String text() {
            return "task " + task + " attempt " + attempt + " on executor " + executor + ": " + reason;
        }
    }
}
