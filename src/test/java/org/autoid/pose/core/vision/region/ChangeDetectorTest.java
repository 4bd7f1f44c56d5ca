package org.autoid.pose.core.vision.region;

import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;

import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

/** The change detector on flat synthetic frames: what counts as a change, where, and what it leaves aside. */
class ChangeDetectorTest {
    private static RgbU8 table(int w, int h, int gray) {
        RgbU8 img = new RgbU8(w, h);
        java.util.Arrays.fill(img.data, (byte) gray);
        return img;
    }

    private static RgbU8 withBox(RgbU8 base, int x0, int y0, int x1, int y1, int r, int g, int b) {
        RgbU8 img = new RgbU8(base.width, base.height);
        System.arraycopy(base.data, 0, img.data, 0, base.data.length);
        for (int y = y0; y < y1; y++) for (int x = x0; x < x1; x++) img.set(x, y, r, g, b);
        return img;
    }

    @Test
    void theFirstFrameCountsAsChangedAndTheSameFrameAgainDoesNot() {
        ChangeDetector cd = new ChangeDetector();
        RgbU8 t = table(640, 480, 90);
        assertThat(cd.changedOutside(t, List.of())).as("nothing to compare with").isTrue();
        assertThat(cd.step()).isEqualTo(10);
        assertThat(cd.changedOutside(t, List.of())).isFalse();
        assertThat(cd.changedCells()).isZero();
        assertThat(cd.changedBox()).isNull();
    }

    @Test
    void aBoxPutDownAwayFromTheTrackedMarkersIsAChangeWhereItLies() {
        ChangeDetector cd = new ChangeDetector();
        RgbU8 t = table(320, 240, 90);
        cd.changedOutside(t, List.of());
        // a dark box face, 40 x 20 px, with a tracked marker far away
        RgbU8 b = withBox(t, 200, 100, 240, 120, 20, 20, 25);
        List<SearchHint> tracked = List.of(new SearchHint(60, 60, 25));
        assertThat(cd.changedOutside(b, tracked)).isTrue();
        assertThat(cd.changedCells()).isEqualTo(8 * 4); // 5 px cells, sampled at their centres
        assertThat(cd.changedBox()).containsExactly(200, 100, 240, 120);
        // it stays: no change in the next frame
        assertThat(cd.changedOutside(b, tracked)).isFalse();
        // and taken away: a change again
        assertThat(cd.changedOutside(t, tracked)).isTrue();
    }

    @Test
    void aChangeNearATrackedMarkerIsItsOwnBoxMoving() {
        ChangeDetector cd = new ChangeDetector();
        RgbU8 t = table(320, 240, 90);
        cd.changedOutside(t, List.of());
        RgbU8 b = withBox(t, 200, 100, 240, 120, 20, 20, 25);
        // the marker at the box's centre, its disc 20 px: grown by 1.8 (+ a cell) it holds the whole face (corners 22 px out)
        assertThat(cd.changedOutside(b, List.of(new SearchHint(220, 110, 20)))).isFalse();
        assertThat(cd.changedCells()).isZero();
        // not grown as much, the face's ends lie outside it
        ChangeDetector tight = new ChangeDetector(ChangeDetector.DEFAULT_THRESHOLD, ChangeDetector.DEFAULT_MIN_CELLS, 1.0);
        tight.changedOutside(t, List.of());
        assertThat(tight.changedOutside(b, List.of(new SearchHint(220, 110, 10)))).isTrue();
    }

    @Test
    void noiseBelowTheThresholdAndFewerCellsThanNeededAreNoChange() {
        ChangeDetector cd = new ChangeDetector();
        RgbU8 t = table(320, 240, 90);
        cd.changedOutside(t, List.of());
        // every pixel 35 gray levels brighter (under the threshold of 40)
        assertThat(cd.changedOutside(table(320, 240, 125), List.of())).isFalse();
        // two sampled pixels flip (a speck, a hot pixel): fewer than the 3 cells needed
        RgbU8 speck = table(320, 240, 125);
        speck.set(2, 2, 255, 255, 255);
        speck.set(7, 2, 255, 255, 255);
        assertThat(cd.changedOutside(speck, List.of())).isFalse();
        assertThat(cd.changedCells()).isEqualTo(2);
        // gray is luma: a change of hue at the same luma is not seen, one of luma is
        RgbU8 red = table(320, 240, 125);
        for (int y = 0; y < 240; y++) for (int x = 0; x < 320; x++) red.set(x, y, 255, 56, 125);
        assertThat(cd.changedOutside(red, List.of())).isFalse();
    }

    @Test
    void aViewIntoALargerBufferIsReadThroughItsOffsetAndStride() {
        ChangeDetector cd = new ChangeDetector();
        RgbU8 big = table(400, 300, 90);
        RgbU8 view = new RgbU8(big.data, 320, 240, big.stride, big.index(40, 30));
        cd.changedOutside(view, List.of());
        // outside the view: nothing
        for (int y = 0; y < 30; y++) for (int x = 0; x < 400; x++) big.set(x, y, 250, 250, 250);
        assertThat(cd.changedOutside(view, List.of())).isFalse();
        // inside it, at view (100..140, 50..70)
        for (int y = 80; y < 100; y++) for (int x = 140; x < 180; x++) big.set(x, y, 250, 250, 250);
        assertThat(cd.changedOutside(view, List.of())).isTrue();
        assertThat(cd.changedBox()).containsExactly(100, 50, 140, 70);
    }

    @Test
    void readInRowSetsABoxIsSeenInTheFrameItAppearsInWhicheverSetIsRead() {
        RgbU8 t = table(320, 240, 90);
        // a dark box face 40 x 60 px (8 x 12 cells, so 2 rows of every set of 6)
        RgbU8 b = withBox(t, 200, 100, 240, 160, 20, 20, 25);
        for (int start = 0; start < ChangeDetector.DEFAULT_PHASES; start++) {
            ChangeDetector cd = ChangeDetector.interleaved();
            cd.changedOutside(t, List.of());
            for (int i = 0; i < start; i++) assertThat(cd.changedOutside(t, List.of())).isFalse();
            assertThat(cd.changedOutside(b, List.of())).as("put down when row set %d is read", start).isTrue();
            assertThat(cd.changedCells()).as("two rows of 8 cells").isEqualTo(2 * 8);
            // the other sets have not seen it yet: each finds it once, then nothing changes
            for (int i = 1; i < ChangeDetector.DEFAULT_PHASES; i++) assertThat(cd.changedOutside(b, List.of())).isTrue();
            for (int i = 0; i < ChangeDetector.DEFAULT_PHASES; i++) assertThat(cd.changedOutside(b, List.of())).isFalse();
        }
    }

    @Test
    void readInRowSetsWhatATrackedBoxUncoversIsExplainedByWhereItWasWhenThoseRowsWereRead() {
        RgbU8 t = table(320, 240, 90);
        RgbU8 atA = withBox(t, 60, 100, 100, 140, 20, 20, 25), atB = withBox(t, 200, 100, 240, 140, 20, 20, 25);
        List<SearchHint> hintA = List.of(new SearchHint(80, 120, 15)), hintB = List.of(new SearchHint(220, 120, 15));
        ChangeDetector cd = ChangeDetector.interleaved(), fullOnly = new ChangeDetector();
        cd.changedOutside(atA, hintA);
        fullOnly.changedOutside(atA, hintA);
        for (int i = 0; i < ChangeDetector.DEFAULT_PHASES; i++) assertThat(cd.changedOutside(atA, hintA)).isFalse();
        // one frame later the tracked box is at B (a fast slide; the grid read whole compares with one frame before)
        assertThat(cd.changedOutside(atB, hintB)).as("what it uncovered at A lies in the disc it had there").isFalse();
        assertThat(cd.changedCells()).isZero();
        // the rule is the old disc, not the row sets: without it the uncovered face at A would count
        ChangeDetector noMemory = new ChangeDetector();
        noMemory.changedOutside(atA, List.of());
        assertThat(noMemory.changedOutside(atB, hintB)).isTrue();
        // a box put down at C while B is tracked is still a change
        RgbU8 withC = withBox(atB, 120, 180, 160, 220, 20, 20, 25);
        boolean seen = false;
        for (int i = 0; i < ChangeDetector.DEFAULT_PHASES && !seen; i++) seen = cd.changedOutside(withC, hintB);
        assertThat(seen).isTrue();
        assertThatThrownBy(() -> new ChangeDetector(40, 3, 1.8, 64, 0)).hasMessageContaining("row sets");
    }

    @Test
    void aFrameOfAnotherSizeStartsAfreshAndBadSettingsAreRefused() {
        ChangeDetector cd = new ChangeDetector();
        cd.changedOutside(table(320, 240, 90), List.of());
        assertThat(cd.changedOutside(table(640, 480, 90), List.of())).isTrue();
        assertThat(cd.changedOutside(table(640, 480, 90), List.of())).isFalse();
        assertThatThrownBy(() -> new ChangeDetector(0, 3, 1.8)).hasMessageContaining("threshold");
        assertThatThrownBy(() -> new ChangeDetector(40, 0, 1.8)).hasMessageContaining("cells");
        assertThatThrownBy(() -> new ChangeDetector(40, 3, 0.5)).hasMessageContaining("growth");
        assertThatThrownBy(() -> new ChangeDetector(40, 3, 1.8, 2)).hasMessageContaining("columns");
    }
}
