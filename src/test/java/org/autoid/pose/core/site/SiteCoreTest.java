package org.autoid.pose.core.site;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import net.jqwik.api.constraints.IntRange;
import org.junit.jupiter.api.Test;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Random;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.data.Offset.offset;

class SiteCoreTest {
    static Observation obs(String st, double x, double y, double yaw, int side, double q, long t) {
        return new Observation(st, "E", x, y, 0.025, yaw, side, q, t);
    }

    @Test
    void sitePoseParsesAndMovesTheTableFrame() {
        SiteTransform t = SiteTransform.parse("2.5, -1, 90");
        double[] s = t.toSite(1, 0);
        assertThat(s[0]).isCloseTo(2.5, offset(1e-12));
        assertThat(s[1]).isCloseTo(0, offset(1e-12));
        assertThat(t.toSiteYaw(300)).isCloseTo(30, offset(1e-12));
        assertThatThrownBy(() -> SiteTransform.parse("1,2")).hasMessageContaining("X,Y,YAW_DEG");
        assertThatThrownBy(() -> SiteTransform.parse("1,x,3")).hasMessageContaining("--site-pose");
    }

    @Property(tries = 200)
    void toTableUndoesToSite(@ForAll @DoubleRange(min = -100, max = 100) double x, @ForAll @DoubleRange(min = -100, max = 100) double y,
                             @ForAll @DoubleRange(min = -720, max = 720) double yaw) {
        SiteTransform t = new SiteTransform(x, y, yaw);
        double[] s = t.toSite(0.3, -0.2);
        double[] b = t.toTable(s[0], s[1]);
        assertThat(b[0]).isCloseTo(0.3, offset(1e-9));
        assertThat(b[1]).isCloseTo(-0.2, offset(1e-9));
    }

    @Test
    void anglesWrap() {
        assertThat(Angles.normalize(-10)).isEqualTo(350);
        assertThat(Angles.difference(359, 1)).isEqualTo(2);
        assertThat(Angles.difference(90, 270)).isEqualTo(180);
    }

    @Test
    void agreeingStationsAreAveragedByQualityTheYawOnTheCircle() {
        SiteFusion.Result r = SiteFusion.fuse(List.of(obs("a", 1.000, 2.000, 359.5, 1, 0.75, 10), obs("b", 1.004, 2.000, 0.5, 1, 0.25, 12)));
        assertThat(r.conflicts()).isEmpty();
        assertThat(r.pose().x()).isCloseTo(1.001, offset(1e-12));
        assertThat(Angles.difference(r.pose().yawDeg(), 359.75)).isLessThan(0.01); // not 270 (the naive mean of 359.5 and 0.5 is 180)
        assertThat(r.pose().seenBy()).containsExactly("a", "b");
        assertThat(r.pose().timeMs()).isEqualTo(12);
    }

    @Test
    void beyondTenMillimetresTwoDegreesOrAnotherSideIsAConflictNamingBothNeverAnAverage() {
        Observation a = obs("a", 0, 0, 10, 1, 0.9, 0);
        for (Observation b : List.of(obs("b", 0.011, 0, 10, 1, 0.5, 0), obs("b", 0, 0, 12.5, 1, 0.5, 0), obs("b", 0, 0, 10, 2, 0.5, 0))) {
            SiteFusion.Result r = SiteFusion.fuse(List.of(b, a));
            assertThat(r.conflicts()).hasSize(1);
            assertThat(r.conflicts().get(0).a().station()).isEqualTo("a");
            assertThat(r.conflicts().get(0).b().station()).isEqualTo("b");
            assertThat(r.pose().x()).isEqualTo(0);
            assertThat(r.pose().yawDeg()).isEqualTo(10);
            assertThat(r.pose().seenBy()).containsExactly("a");
        }
        assertThat(SiteFusion.fuse(List.of(a, obs("b", 0.0099, 0, 11.9, 1, 0.5, 0))).conflicts()).isEmpty();
    }

    @Test
    void handOffKeepsTheObjectContinuousAndNeverFusesWhereItWasWithWhereItIs() {
        ObjectTracker tr = new ObjectTracker(100);
        List<SitePose> path = new ArrayList<>();
        // the box moves along x at 0.5 m/s; station a sees x < 1.05, b sees x > 0.95 (overlap 0.95..1.05), frames every 33 ms
        for (int i = 0; i <= 90; i++) {
            long t = i * 33L;
            double x = 0.5 * t / 1000.0;
            for (String st : List.of("a", "b")) {
                if (st.equals("a") && x > 1.05 || st.equals("b") && x < 0.95) continue;
                ObjectTracker.Update u = tr.add(obs(st, x, 0, 0, 1, 0.8, t));
                assertThat(u.conflicts()).as("at %d ms", t).isEmpty();
                path.add(u.pose());
            }
        }
        for (int i = 1; i < path.size(); i++) {
            assertThat(path.get(i).x() - path.get(i - 1).x()).as("step %d", i).isBetween(-1e-9, 0.0170);
        }
        assertThat(path.get(0).seenBy()).containsExactly("a");
        assertThat(path).anyMatch(p -> p.seenBy().size() == 2);
        assertThat(path.get(path.size() - 1).seenBy()).containsExactly("b");
        assertThat(tr.last("E").x()).isCloseTo(0.5 * 90 * 33 / 1000.0, offset(1e-9));
        // a late redelivery from a changes nothing
        assertThat(tr.add(obs("a", 0.1, 0, 0, 1, 0.8, 0))).isNull();
    }

    @Property(tries = 50)
    void dedupTakesEachSeqOnceWhateverTheOrder(@ForAll @IntRange(min = 1, max = 3000) int n, @ForAll long seed) {
        List<Long> msgs = new ArrayList<>();
        for (long s = 1000; s < 1000 + n; s++) {
            msgs.add(s);
            if (s % 3 == 0) msgs.add(s); // redelivered
        }
        Random r = new Random(seed);
        // reordering as a reconnect gives it: blocks re-sent out of order
        for (int i = 0; i < msgs.size(); i++) {
            int j = Math.min(msgs.size() - 1, i + r.nextInt(50));
            Collections.swap(msgs, i, j);
        }
        SeqDedup d = new SeqDedup();
        long first = 0;
        for (long s : msgs) if (d.firstTime("st", s)) first++;
        assertThat(first).isEqualTo(n);
        assertThat(d.duplicates()).isEqualTo(msgs.size() - n);
        assertThat(d.firstTime("other", 1000)).isTrue();
    }

    @Test
    void dedupSlidesItsWindowOverLongRuns() {
        SeqDedup d = new SeqDedup();
        for (long s = 0; s < 3L * SeqDedup.WINDOW; s++) assertThat(d.firstTime("st", s)).isTrue();
        assertThat(d.firstTime("st", 5)).isFalse();
        assertThat(d.firstTime("st", 3L * SeqDedup.WINDOW - 1)).isFalse();
        assertThat(d.firstTime("st", 10L * SeqDedup.WINDOW)).isTrue(); // a restarted station skips ahead
        assertThat(d.firstTime("st", 10L * SeqDedup.WINDOW)).isFalse();
        assertThat(d.firstTime("st", 10L * SeqDedup.WINDOW - 3)).isTrue(); // just below, still in the window: late, not a duplicate
    }
}
