package org.autoid.pose.station;

import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.autoid.ObjectInfo;
import org.autoid.pose.core.pose.FramePose;

import java.util.Objects;
import java.util.Optional;

/**
 * One tag's outcome in one frame.
 *
 * @param epcHex  the EPC as the reader sent it (hex)
 * @param epc     decoded, when it is an EPC this station decodes (GID-96, SGTIN-96, SSCC-96)
 * @param info    the box from ONS/PML, when the lookup has succeeded
 * @param status  the outcome
 * @param pose    the pose finder's answer (null unless the status is OK, NO_MARKER or AMBIGUOUS)
 * @param message why (the pose finder's reason, the lookup's error, ...)
 * @param trackId the table track the result comes from ({@code core.track}), -1 for none
 * @param boundBy the rule that bound the EPC to that track ({@code module}, {@code arrival}, {@code zone}), or null
 */
public record TagResult(String epcHex, Optional<Epc> epc, Optional<ObjectInfo> info, Status status, FramePose pose,
                        String message, long trackId, String boundBy) {
    public enum Status {
        OK("ok"), NO_MARKER("no-marker"), AMBIGUOUS("ambiguous"), LOOKUP_PENDING("lookup-pending"),
        LOOKUP_FAILED("lookup-failed"), ERROR("error");

        public final String word;

        Status(String word) {
            this.word = word;
        }
    }

    public TagResult {
        Objects.requireNonNull(epcHex, "epcHex");
        Objects.requireNonNull(epc, "epc");
        Objects.requireNonNull(info, "info");
        Objects.requireNonNull(status, "status");
        message = message == null ? "" : message;
    }

    public TagResult(String epcHex, Optional<Epc> epc, Optional<ObjectInfo> info, Status status, FramePose pose, String message) {
        this(epcHex, epc, info, status, pose, message, -1, null);
    }

    /** The EPC as a pure-identity URI when decoded, else the reader's hex. */
    public String epcText() {
        return epc.map(Epc::toPureUri).orElse(epcHex);
    }
}
