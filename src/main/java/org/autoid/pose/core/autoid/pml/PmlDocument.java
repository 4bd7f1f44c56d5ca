package org.autoid.pose.core.autoid.pml;

import java.util.List;
import java.util.Objects;
import java.util.Optional;

/**
 * The part of a PML document the pose station reads, whichever form it came in (the paper's
 * {@code <PML><MSR/>...</PML>} or PML Core 1.0): the tagged object's ID, a name, the measurements.
 */
public record PmlDocument(Optional<String> id, Optional<String> name, List<Measurement> measurements) {
    public PmlDocument {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(name, "name");
        measurements = List.copyOf(measurements);
    }
}
