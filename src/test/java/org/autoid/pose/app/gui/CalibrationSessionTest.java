package org.autoid.pose.app.gui;

import org.autoid.pose.app.gui.calib.CalibrationSession;
import org.autoid.pose.app.gui.calib.CalibrationTerms;
import org.autoid.pose.app.gui.calib.CapturedView;
import org.autoid.pose.core.calib.CalibrationException;
import org.autoid.pose.core.calib.CalibrationException.Reason;
import org.autoid.pose.core.calib.CalibrationException.Setting;
import org.autoid.pose.core.calib.CameraCalibrator;
import org.autoid.pose.core.calib.SheetView;
import org.autoid.pose.core.geometry.CameraParams;
import org.autoid.pose.core.vision.image.RgbU8;
import org.junit.jupiter.api.Test;

import java.util.List;
import java.util.Map;

import static org.assertj.core.api.Assertions.assertThat;

/** The wizard's state without a window: a result belongs to the views it was fitted on; one image size; the refusals in the window's words. */
class CalibrationSessionTest {
    static CapturedView view(int w, int h, double z) {
        return new CapturedView(new RgbU8(w, h), new SheetView(w, h, List.of(), List.of(), z), "test");
    }

    static CameraCalibrator.Result result() {
        return new CameraCalibrator.Result(CameraParams.paperRig(), 0.1, 0.3, Map.of(), List.of(), List.of(), 0, 1, List.of());
    }

    @Test
    void changingTheViewsDropsTheResultAndTheRefusal() {
        CalibrationSession s = new CalibrationSession();
        s.views().add(view(320, 240, 0));
        s.succeeded(result());
        assertThat(s.result()).isNotNull();
        s.views().add(view(320, 240, 0.05));
        assertThat(s.result()).isNull();
        s.refused("no");
        assertThat(s.refusal()).isEqualTo("no");
        s.views().remove(0);
        assertThat(s.refusal()).isNull();
        s.refused("again");
        s.succeeded(result());
        assertThat(s.refusal()).isNull();
        assertThat(s.nextSimulated()).isZero();
        assertThat(s.nextSimulated()).isEqualTo(1);
    }

    @Test
    void oneImageSizeAndViewsNamedAsListed() {
        CalibrationSession s = new CalibrationSession();
        assertThat(s.sizeProblem(640, 480)).isNull();
        s.views().addAll(view(320, 240, 0), view(320, 240, 0.05));
        assertThat(s.sizeProblem(320, 240)).isNull();
        assertThat(s.sizeProblem(640, 480)).contains("640×480").contains("320×240").contains("one image size");
        List<CameraCalibrator.View> v = s.calibratorViews();
        assertThat(v).extracting(CameraCalibrator.View::name).containsExactly("view 1", "view 2");
        assertThat(v.get(1).sheetZ()).isEqualTo(0.05);
    }

    @Test
    void refusalsNameTheWizardsControlsInsteadOfTheCommandLine() {
        assertThat(CalibrationTerms.inWindowTerms(CalibrationException.of(Reason.ONE_VIEW_FOR_LENS_K, "keep k fixed with ", Setting.LENS_K)))
                .isEqualTo("keep k fixed with “fix lens k”");
        assertThat(CalibrationTerms.inWindowTerms(CalibrationException.of(Reason.UNCONSTRAINED, "fix the height (", Setting.HEIGHT,
                ", measured) or the field of view (", Setting.FOV, "), or add views with the sheet raised by a known height (", Setting.SHEET_Z,
                "); for this ", Setting.SHEET, "?")))
                .isEqualTo("fix the height (“fix height”, measured) or the field of view (“fix fov”), or add views with the sheet raised by a known height (“sheet raised by”); for this “sheet”?");
        assertThat(CalibrationTerms.inWindowTerms(new CalibrationException(Reason.NO_VIEWS, "no views"))).isEqualTo("no views");
    }
}
