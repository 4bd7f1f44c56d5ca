package org.autoid.pose.core.sim;

import java.util.List;

/**
 * What stands on a simulated table at a time (issue 13): the boxes (each an {@link TableScript.Actor}
 * by index: its EPC and box class) and their states, and the hands over them. The demo
 * {@link TableScript} is one; the window's boxes placed by hand are another. {@link #actors()} only
 * grows and an index always names the same actor, so states read at one moment stay valid
 * against the actors read a moment later (a table may change on another thread).
 */
public interface TableScene {
    /** Every box the table has had, by index (a removed box stays, not present). */
    List<TableScript.Actor> actors();

    /** Every box's state at {@code t} seconds (the camera's clock). */
    List<TableScript.BoxState> at(double t);

    /** The hands over the table at {@code t}. */
    List<TableScript.Hand> handsAt(double t);
}
