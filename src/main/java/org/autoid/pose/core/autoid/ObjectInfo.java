package org.autoid.pose.core.autoid;

import org.autoid.pose.core.geometry.BoxDimensions;

import java.util.Objects;
import java.util.Optional;
import java.util.OptionalDouble;

/**
 * What the Auto-ID side knows about a tagged box: its EPC (a PML file alone may not carry one),
 * its dimensions in metres with the marker module (marker.md: an explicit PML {@code Module}
 * wins over the default rule), that explicit module if there was one, and a name.
 */
public record ObjectInfo(Optional<Epc> epc, BoxDimensions dimensions, OptionalDouble explicitModule, Optional<String> name) {

    public ObjectInfo {
        Objects.requireNonNull(epc, "epc");
        Objects.requireNonNull(dimensions, "dimensions");
        Objects.requireNonNull(explicitModule, "explicitModule");
        Objects.requireNonNull(name, "name");
        if (explicitModule.isPresent() && explicitModule.getAsDouble() != dimensions.module()) {
            throw new IllegalArgumentException("explicit module " + explicitModule.getAsDouble()
                    + " differs from the dimensions' module " + dimensions.module());
        }
    }

    /**
     * @param epc    may be null (no EPC known)
     * @param module the PML's explicit module in metres, or null to apply marker.md's default rule
     * @param name   may be null
     */
    public static ObjectInfo of(Epc epc, double length, double width, double height, Double module, String name) {
        BoxDimensions box = module == null ? BoxDimensions.of(length, width, height)
                : new BoxDimensions(length, width, height, module);
        return new ObjectInfo(Optional.ofNullable(epc), box,
                module == null ? OptionalDouble.empty() : OptionalDouble.of(module), Optional.ofNullable(name));
    }

    /** The same object identified by the EPC that was read (the one ONS resolved). */
    public ObjectInfo withEpc(Epc read) {
        return new ObjectInfo(Optional.of(read), dimensions, explicitModule, name);
    }
}
