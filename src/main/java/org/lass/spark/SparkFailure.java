package org.lass.spark;

/**
 * A failure of Spark itself (start-up, executors, a lost job, a task's own error): one line for
 * the user. {@link #sparkMessage} finds that line in what Spark threw.
 */
final class SparkFailure extends RuntimeException {
    private static final long serialVersionUID = 1L;

    SparkFailure(String message, Throwable cause) {
        super(message, cause);
    }

    /** The innermost useful line of a Spark exception: the cause's message, without Spark's stage prefix. */
    static String sparkMessage(Throwable e) {
        Throwable deepest = e;
        while (deepest.getCause() != null && deepest.getCause() != deepest) {
            deepest = deepest.getCause();
        }
        String message = deepest.getMessage() != null && !deepest.getMessage().isBlank() ? deepest.getMessage()
            : e.getMessage() != null ? e.getMessage() : e.toString();
        String line = message.split("\\R", 2)[0].trim();
        return line.replaceFirst("^Job aborted due to stage failure: ", "");
    }
}
