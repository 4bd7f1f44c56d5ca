package org.autoid.pose.packaging;

import org.junit.jupiter.api.Test;

import javax.imageio.ImageIO;
import java.awt.image.BufferedImage;
import java.io.File;

import static org.assertj.core.api.Assertions.assertThat;

class PackageIconTest {
    /** The committed icon is the project's own marker drawing, not an outside asset: redrawn, it is the same pixels. */
    @Test
    void theCommittedIconIsSide1sMarkerAsPackageIconDrawsIt() throws Exception {
        BufferedImage committed = ImageIO.read(new File("src/deb/resources/pose.png")), drawn = PackageIcon.draw();
        assertThat(committed.getWidth()).isEqualTo(PackageIcon.SIZE);
        assertThat(committed.getHeight()).isEqualTo(PackageIcon.SIZE);
        int differ = 0;
        for (int y = 0; y < PackageIcon.SIZE; y++)
            for (int x = 0; x < PackageIcon.SIZE; x++) if (committed.getRGB(x, y) != drawn.getRGB(x, y)) differ++;
        assertThat(differ).isZero();
    }
}
