#!/usr/bin/env bash
# ParaView (Debian 12's 5.11, headless under Xvfb) opens a run as a user would: every XDMF reader
# gives one cell per particle with the HDF5's points, pressures and times
# (tests/paraview/check_snapshots.py), and scripts/paraview_view.py draws the fluid coloured by
# pressure (a picture of many colours, not a blank view). Exit 77 (skipped) where pvbatch or
# xvfb-run is missing: scripts/setup.sh --paraview installs them (CI does).
#   tests/paraview_test.sh FLUME SOURCE_DIR
set -euo pipefail
flume="$1"
src="$2"
command -v pvbatch > /dev/null && command -v xvfb-run > /dev/null || { echo "paraview test: pvbatch or xvfb-run missing (scripts/setup.sh --paraview)"; exit 77; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work"
# The shipped dam break, three snapshots 2 ms apart.
sed -e 's/^end_time_s: .*/end_time_s: 0.004/' -e 's/snapshot_interval_s: .*/snapshot_interval_s: 0.002/' \
  "$src/cases/dam_break/collapse.yaml" > scene.yaml
"$flume" run scene.yaml --out run --quiet --threads 1 > /dev/null
# -noreset: Xvfb otherwise resets when its last client leaves, and a client connecting during the
# reset is refused ("bad X server connection").
xvfb-run -a -s "-screen 0 1600x1200x24 -noreset" bash -c "
  pvbatch '$src/tests/paraview/check_snapshots.py' run &&
  pvbatch '$src/scripts/paraview_view.py' run --png view.png --state view.pvsm > view.txt &&
  pvbatch '$src/tests/paraview/count_colours.py' view.png 20"
cat view.txt
test -s view.pvsm
