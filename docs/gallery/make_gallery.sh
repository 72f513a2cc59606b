#!/bin/bash
# Makes the README's gallery into OUT_DIR, from the repository root's maps and
# test data: the Fig. 14 strip of the hallway demo, the active-sensing curves on
# the corridor, an office navigation run, and the time-per-update study.
#
#   docs/gallery/make_gallery.sh AMLOC OUT_DIR
set -euo pipefail
amloc=$1 out=$2
repo=$(cd "$(dirname "$0")/../.." && pwd)
work="$out/work"
rm -rf "$work"
mkdir -p "$work"
cd "$repo"
"$amloc" simulate --map maps/hallway_grid.yaml --seed 1 --out "$work/hallway.log" --quiet
"$amloc" localize --map maps/hallway_grid.yaml --log "$work/hallway.log" --sensor sonar \
  --figures "$work/hallway" --strip 1,3,7,last --quiet
"$amloc" experiment active-sensing --map maps/corridor.yaml --runs 3 --steps 25 \
  --out "$work/sensing" > /dev/null
"$amloc" navigate --map maps/office.yaml --seed 1 --figures "$work/office" > /dev/null 2>&1
"$amloc" study resolutions --map maps/intel/intel.yaml --log tests/data/intel_head.log.gz \
  --sensor laser --xy-res 0.2,0.4,0.8 --angles 36 --out "$work/resolutions" > /dev/null
cp "$work/hallway/strip.png" "$out/hallway_strip.png"
cp "$work/sensing/entropy.png" "$out/active_sensing_entropy.png"
cp "$work/office/path.png" "$out/office_navigation.png"
cp "$work/resolutions/time_vs_cells.png" "$out/resolution_time.png"
rm -rf "$work"
