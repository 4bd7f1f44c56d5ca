package org.autoid.pose.adapter.reader.sim;

/** What the simulator can do wrong to one reply (see {@link FaultPlan}). */
public enum SimFault {
    /** Send nothing at all. */
    DROP_REPLY,
    /** Line noise: a line of random bytes (some non-ASCII) before the reply. */
    GARBAGE,
    /** A line of 300 characters before the reply (IM5 lines are at most 255). */
    LONG_LINE,
    /** One byte of the reply's first line has its high bit set (a corrupted byte). */
    NON_ASCII,
    /** Only the first half of the first line, no line end, nothing more. */
    HALF_LINE,
    /** The reply's lines but not its {@code OK>}. */
    MISSING_OK,
    /** The reply after {@link FaultPlan#delayMs()} extra milliseconds. */
    DELAY,
    /** Drop the connection instead of answering. */
    DISCONNECT,
    /** Stop answering altogether (a pulled RS-232 cable: no error, just silence) until {@link FaultPlan#clear()}. */
    SILENCE,
    /** {@code RDERR} instead of the reply. */
    ERROR_REPLY,
    /** An {@code EVT:TAG} line in the middle of the reply. */
    EVENT_INSIDE_REPLY
}
