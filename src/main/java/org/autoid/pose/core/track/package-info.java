/**
 * Identity on a table with many boxes, identical ones too (issue 13; the paper's §6.3 names
 * "multiple objects, object occlusion" as the approach's weak aspect): {@link Tracker} follows
 * markers from frame to frame in table coordinates, {@link Binder} ties each EPC in the reader's
 * field to at most one track and names the rule that did it. Pure: time comes in with the frame.
 */
package org.autoid.pose.core.track;
