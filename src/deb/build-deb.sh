#!/usr/bin/env bash
# Builds the Debian package (issue 19) from the shaded jar: mvn -B -P deb package runs
#   src/deb/build-deb.sh VERSION TARGET_DIR
# and leaves TARGET_DIR/pose_<version>-1_amd64.deb.
#
# 1. jpackage (JDK 17) makes the package: the app image (native launcher bin/pose, the jar in
#    lib/app, a runtime trimmed by jlink in lib/runtime), the desktop entry and icon, the
#    maintainer scripts from src/deb/resources (the pose user, /etc/pose, /var/lib/pose).
#    The runtime holds JDK modules only; JavaFX stays inside the shaded jar on the class path,
#    where the jar has always run it (linking JavaFX as modules would load it twice).
# 2. jpackage 17 installs under /opt/pose only, so the package is unpacked and packed again with
#    what Debian expects elsewhere: /usr/bin/pose, the systemd units in /lib/systemd/system, the
#    README, docs/install.md and example configs in /usr/share/doc/pose. Those files belong to the package (dpkg -S).
#    The control file gains Recommends: the GStreamer plugins (jpackage 17 has no option for it).
set -euo pipefail
version=${1:?usage: build-deb.sh VERSION TARGET_DIR}
target=$(cd "${2:?usage: build-deb.sh VERSION TARGET_DIR}" && pwd)
here=$(cd "$(dirname "$0")" && pwd)
for tool in jpackage jdeps fakeroot dpkg-deb; do
  command -v "$tool" >/dev/null 2>&1 || { echo "build-deb: $tool not found (Debian: apt-get install openjdk-17-jdk-headless fakeroot)" >&2; exit 1; }
done
[ -f "$target/pose.jar" ] || { echo "build-deb: $target/pose.jar missing (the shade step makes it)" >&2; exit 1; }

# What --camera-url rtsp://... and --camera-pipeline load at run time (docs/station.md; the list is
# GstRuntime.DEBIAN_PACKAGES, and DebPackageIT checks the two agree). Recommends, not Depends: a
# station on a webcam, a folder, MJPEG over HTTP or the simulator never loads GStreamer.
# libv4l-0: the webcam driver's native grabber loads libv4l2.so.0 (WebcamFrameSource.DEBIAN_PACKAGE).
recommends="gstreamer1.0-plugins-base, gstreamer1.0-plugins-good, gstreamer1.0-plugins-bad, gstreamer1.0-libav, libv4l-0"

# Debian versions: a '-' starts the Debian revision, and 0.1.0~SNAPSHOT sorts before 0.1.0.
deb_version=${version//-/\~}
work=$target/deb
rm -rf "$work" "$target"/pose_*.deb
mkdir -p "$work/input"
cp "$target/pose.jar" "$work/input/"

# The JDK modules the classes use, plus those reached only through service lookup: elliptic-curve
# TLS (https PML, ssl:// MQTT) and the extra charsets.
modules=$(jdeps --print-module-deps --ignore-missing-deps --multi-release base "$work/input/pose.jar")
modules="$modules,jdk.crypto.ec,jdk.charsets"
echo "build-deb: runtime modules $modules"

# Compression: gzip keeps a CI build short; DPKG_DEB_COMPRESSOR_TYPE=xz for a smaller release.
# jpackage's own package is only unpacked again, so it is not compressed at all.
DPKG_DEB_COMPRESSOR_TYPE=none jpackage --type deb \
  --name pose --app-version "$deb_version" \
  --description "Pose station: which box, where on the table, turned how, which side up (RFID + ONS/PML + camera)" \
  --vendor "pose station" --copyright "pose station contributors" \
  --input "$work/input" --main-jar pose.jar --main-class org.autoid.pose.Launcher \
  --add-modules "$modules" \
  --jlink-options "--strip-debug --no-man-pages --no-header-files --strip-native-commands" \
  --icon "$here/resources/pose.png" --resource-dir "$here/resources" \
  --install-dir /opt --linux-package-name pose --linux-deb-maintainer pose@localhost \
  --linux-menu-group "Science;Engineering;" --linux-app-category science --linux-shortcut \
  --linux-package-deps adduser \
  --dest "$work/jpackage"

jdeb=$(ls "$work"/jpackage/pose_*.deb)
out="$target/$(basename "$jdeb")"
root="$work/root"
# One fakeroot session: files unpacked and packed again stay owned by root in the package.
fakeroot -- bash -euo pipefail -c '
  jdeb=$1 root=$2 here=$3 docs=$4 out=$5 recommends=$6
  dpkg-deb -R "$jdeb" "$root"
  grep -q "^Depends:" "$root/DEBIAN/control" || { echo "build-deb: jpackage wrote no Depends line" >&2; exit 1; }
  sed -i "/^Depends:/a Recommends: $recommends" "$root/DEBIAN/control"
  cp -R "$here/root/." "$root/"
  mkdir -p "$root/usr/bin"
  ln -s /opt/pose/bin/pose "$root/usr/bin/pose"
  install -m 0644 "$docs/README.md" "$docs/docs/install.md" "$root/usr/share/doc/pose/"
  chmod -R u=rwX,go=rX "$root/lib" "$root/usr"
  dpkg-deb --build -Z"${DPKG_DEB_COMPRESSOR_TYPE:-gzip}" "$root" "$out" >/dev/null
' build-deb "$jdeb" "$root" "$here" "$(cd "$here/../.." && pwd)" "$out" "$recommends"
rm -rf "$work/jpackage" "$work/input"
echo "build-deb: $out ($(du -h "$out" | cut -f1))"
