package org.autoid.pose.station;

import org.autoid.pose.core.autoid.Epc;
import org.autoid.pose.core.geometry.Side;
import org.autoid.pose.core.sim.TableScript;
import org.junit.jupiter.api.Test;

import java.util.List;
import java.util.concurrent.atomic.AtomicLong;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

/** The window's table of boxes placed by hand (issue 13, point 7), on a clock the test drives. */
class StationHandPlacedTableTest {
    @Test
    void boxesAreAddedSlideWhenDraggedChangeProductAndLeave() {
        AtomicLong now = new AtomicLong();
        HandPlacedTable t = new HandPlacedTable(now::get);
        int a = t.add(HandPlacedTable.Product.SAMPLE), b = t.add(HandPlacedTable.Product.SAMPLE);
        List<HandPlacedTable.Placed> boxes = t.boxes();
        assertThat(boxes).hasSize(2);
        assertThat(Math.hypot(boxes.get(0).x() - boxes.get(1).x(), boxes.get(0).y() - boxes.get(1).y())).isGreaterThanOrEqualTo(0.08);
        assertThat(Epc.fromHex(boxes.get(0).epcHex()).toPureUri()).isEqualTo("urn:epc:id:gid:95100000.12345.1");
        assertThat(Epc.fromHex(boxes.get(1).epcHex()).toPureUri()).isEqualTo("urn:epc:id:gid:95100000.12345.2");

        // dragged 60 mm: it slides at 0.15 m/s, there after 0.4 s
        double x0 = boxes.get(1).x(), y0 = boxes.get(1).y();
        t.moveTo(b, x0, y0 + 0.06);
        now.addAndGet(200_000_000L);
        assertThat(t.boxes().get(1).y() - y0).isCloseTo(0.03, within(1e-9));
        now.addAndGet(300_000_000L);
        assertThat(t.boxes().get(1).y() - y0).isCloseTo(0.06, within(1e-9));
        // the camera's states say the same, by the same index
        TableScript.BoxState s = t.at(0).get(b);
        assertThat(s.present()).isTrue();
        assertThat(s.y() - y0).isCloseTo(0.06, within(1e-9));
        t.turnTo(b, 100);
        t.setSide(b, Side.FRONT);
        assertThat(t.at(0).get(b).yawDeg()).isEqualTo(100);
        assertThat(t.at(0).get(b).side()).isEqualTo(Side.FRONT);

        // another product in its place: another EPC, the old box gone, the actors only grow
        int c = t.setProduct(a, HandPlacedTable.Product.SMALL);
        assertThat(c).isNotEqualTo(a);
        assertThat(t.actors()).hasSize(3);
        assertThat(t.at(0).get(a).present()).isFalse();
        assertThat(Epc.fromHex(t.actors().get(c).epcHex()).toPureUri()).isEqualTo("urn:epc:id:gid:95100000.12346.3");
        assertThat(t.actors().get(c).box()).isEqualTo(TableScript.SMALL_BOX);
        assertThat(t.at(0).get(c).x()).isEqualTo(boxes.get(0).x());

        t.remove(b);
        assertThat(t.boxes()).extracting(HandPlacedTable.Placed::index).containsExactly(c);
        assertThatThrownBy(() -> t.moveTo(b, 0, 0)).isInstanceOf(IllegalArgumentException.class).hasMessageContaining("no box " + b);
    }

    @Test
    void aFullTableRefusesAnotherBoxWithAClearMessage() {
        HandPlacedTable t = HandPlacedTable.of(8, true);
        assertThat(t.boxes()).hasSize(8);
        assertThatThrownBy(() -> t.add(HandPlacedTable.Product.SAMPLE)).isInstanceOf(IllegalStateException.class)
                .hasMessageContaining("no free place");
    }
}
