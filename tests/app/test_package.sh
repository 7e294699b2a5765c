#!/usr/bin/env bash
# Packaging test: builds the .deb with CPack from the build folder, unpacks it into a
# staging root with dpkg -x and runs the packaged executables from there. Checks the
# package holds both executables, the desktop entry, the icon and the presets.
set -euo pipefail
build="$1"
stage="$(mktemp -d)"
trap 'rm -rf "$stage"' EXIT
(cd "$build" && cpack -G DEB -B "$stage/pkg" >"$stage/cpack.log" 2>&1) || {
  cat "$stage/cpack.log"; echo "FAIL: cpack -G DEB failed"; exit 1; }
deb=$(ls "$stage"/pkg/*.deb | head -n 1)
[ -f "$deb" ] || { echo "FAIL: no .deb produced"; exit 1; }
info=$(dpkg-deb --field "$deb" Package)
[ "$info" = "pfslam" ] || { echo "FAIL: package name is '$info'"; exit 1; }
dpkg -x "$deb" "$stage/root"
for f in usr/bin/pfslam usr/bin/pfslam-workbench \
         usr/share/applications/pfslam-workbench.desktop \
         usr/share/icons/hicolor/scalable/apps/pfslam-workbench.svg \
         usr/share/metainfo/org.pfslam.Workbench.metainfo.xml; do
  [ -e "$stage/root/$f" ] || { echo "FAIL: $f missing from the package"; exit 1; }
done
ls "$stage"/root/usr/share/pfslam/presets/*.json >/dev/null 2>&1 || {
  echo "FAIL: no presets in the package"; exit 1; }
version=$("$stage/root/usr/bin/pfslam" --version)
echo "packaged: $version"
[[ "$version" == "pfslam "[0-9]* ]] || { echo "FAIL: unexpected version output '$version'"; exit 1; }
wb=$(QT_QPA_PLATFORM=offscreen "$stage/root/usr/bin/pfslam-workbench" --version)
[[ "$wb" == *"pfslam-workbench"* ]] || { echo "FAIL: workbench --version said '$wb'"; exit 1; }
echo "PASS"
