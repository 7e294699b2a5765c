#!/usr/bin/env bash
# Measures the workbench's responsiveness while the demo runs at full speed: map view
# frames per second and UI event-loop latency (pfslam-workbench --measure-fps), under
# xvfb-run with Mesa's software renderer, with a throw-away settings folder (the saved
# window geometry of the user does not apply; finished runs go to a throw-away project
# folder). Prints the machine load before and after,
# since the figures depend on it. Exit status 1 when the map renders under 20 frames/s.
# Builds nothing: PFSLAM_WORKBENCH points at the executable (default build/release).
# Usage: bench/gui_fps.sh [SECONDS (default 20)] [WIDTHxHEIGHT screen (default 1920x1080)]
#        [extra pfslam-workbench options, e.g. --side-by-side]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${PFSLAM_WORKBENCH:-$here/build/release/app/gui/pfslam-workbench}"
seconds="${1:-20}"
screen="${2:-1920x1080}"
shift $(( $# < 2 ? $# : 2 ))
[[ -x "$bin" ]] || { echo "pfslam-workbench not found at $bin (set PFSLAM_WORKBENCH)" >&2; exit 2; }
settings="$(mktemp -d)"
trap 'rm -rf "$settings"' EXIT

echo "machine: $(nproc) cores; before: $(uptime)"
out="$(XDG_CONFIG_HOME="$settings" PFSLAM_PROJECT_DIR="$settings/project" LIBGL_ALWAYS_SOFTWARE="${LIBGL_ALWAYS_SOFTWARE:-1}" \
  xvfb-run -a -s "-screen 0 ${screen}x24 -noreset" "$bin" --measure-fps "$seconds" "$@")"
echo "$out"
echo "after: $(uptime)"
fps="$(sed -n 's/^map_fps: //p' <<<"$out")"
[[ -n "$fps" ]] || { echo "no map_fps in the output" >&2; exit 2; }
awk -v f="$fps" 'BEGIN { exit (f >= 20.0) ? 0 : 1 }' || { echo "map view under 20 frames/s" >&2; exit 1; }
