package org.autoid.pose.core.autoid;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

import static org.assertj.core.api.Assertions.assertThat;

/** Round trips over random valid EPCs: hex ↔ record ↔ pure URI ↔ tag URI. */
class EpcRoundTripTest {

    @Provide
    Arbitrary<Epc> epcs() {
        return Arbitraries.oneOf(gids(), sgtins(), ssccs());
    }

    Arbitrary<Epc> gids() {
        return Combinators.combine(Arbitraries.longs().between(0, (1L << 28) - 1),
                Arbitraries.longs().between(0, (1L << 24) - 1),
                Arbitraries.longs().between(0, (1L << 36) - 1)).as(Gid96::new);
    }

    Arbitrary<Epc> sgtins() {
        return Arbitraries.integers().between(0, 6).flatMap(p -> Combinators.combine(
                Arbitraries.integers().between(0, 7),
                Arbitraries.strings().numeric().ofLength(12 - p),
                Arbitraries.strings().numeric().ofLength(1 + p),
                Arbitraries.longs().between(0, (1L << 38) - 1)).as(Sgtin96::new));
    }

    Arbitrary<Epc> ssccs() {
        return Arbitraries.integers().between(0, 6).flatMap(p -> Combinators.combine(
                Arbitraries.integers().between(0, 7),
                Arbitraries.strings().numeric().ofLength(12 - p),
                Arbitraries.strings().numeric().ofLength(5 + p)).as(Sscc96::new));
    }

    @Property(tries = 500)
    void hexRoundTrips(@ForAll("epcs") Epc epc) {
        String hex = epc.toHex();
        assertThat(hex).matches("[0-9A-F]{24}");
        assertThat(Epc.fromHex(hex)).isEqualTo(epc);
        assertThat(Epc.parse("H" + hex)).isEqualTo(epc);
        assertThat(Integer.parseInt(hex.substring(0, 2), 16)).isEqualTo(epc.scheme().header());
    }

    @Property(tries = 500)
    void tagUriRoundTrips(@ForAll("epcs") Epc epc) {
        assertThat(Epc.fromUri(epc.toTagUri())).isEqualTo(epc);
        assertThat(Epc.parse(epc.toTagUri()).toHex()).isEqualTo(epc.toHex());
    }

    @Property(tries = 500)
    void pureUriKeepsTheIdentity(@ForAll("epcs") Epc epc) {
        Epc fromPure = Epc.fromUri(epc.toPureUri());
        assertThat(fromPure.toPureUri()).isEqualTo(epc.toPureUri());
        assertThat(fromPure.epcClass()).isEqualTo(epc.epcClass());
        // the pure URI carries no filter: it comes back as 0
        if (fromPure instanceof Sgtin96 s) assertThat(s.filter()).isZero();
        if (fromPure instanceof Sscc96 s) assertThat(s.filter()).isZero();
    }
}
