#!/bin/bash
# --figure-format: belief pictures, the strip, navigation pictures and plots as
# PDF (vectors for LaTeX) instead of PNG; a sharded experiment merged
# draws the same PDF bytes as the unsharded run; an unknown format is refused.
#
#   check_figure_formats.sh AMLOC MAPS_DIR MAP LOG WORK_DIR
set -euo pipefail
amloc=$1 maps=$2 map=$3 log=$4 work=$5
rm -rf "$work"
mkdir -p "$work"
cd "$work"

# Fail unless every file named is a PDF, or unless a folder holds no PNG.
is_pdf() { for f in "$@"; do [ "$(head -c 5 "$f")" = "%PDF-" ] || { echo "$f: not a PDF"; exit 1; }; done; }
no_png() { if compgen -G "$1/*.png" > /dev/null; then echo "$1 holds PNGs"; exit 1; fi; }

"$amloc" localize --map "$map" --log "$log" --xy-res 0.4 --angles 36 --max-steps 4 --quiet \
  --figures pictures --figure-format pdf --strip 1,last > /dev/null
is_pdf pictures/belief_00001.pdf pictures/belief_00004.pdf pictures/strip.pdf
no_png pictures

"$amloc" navigate --map "$maps/office.yaml" --seed 1 --budget 20 --figure-decisions 1 \
  --figures nav --figure-format pdf > /dev/null 2>&1
is_pdf nav/path.pdf nav/decision_01_belief.pdf nav/decision_01_objective.pdf
no_png nav

sensing=(experiment active-sensing --map "$maps/corridor.yaml" --runs 2 --steps 4 --xy-res 0.4
         --angles 36 --figure-format pdf)
"$amloc" "${sensing[@]}" --out full > full.txt 2> /dev/null
grep -q "{entropy,error_xy,error_theta}.pdf" full.txt
is_pdf full/entropy.pdf full/error_xy.pdf full/error_theta.pdf
no_png full
for k in 0 1; do "$amloc" "${sensing[@]}" --shard "$k/2" --out "s$k" > /dev/null 2>&1; done
"$amloc" merge --out merged s0 s1 > /dev/null 2>&1
for f in entropy.pdf error_xy.pdf error_theta.pdf; do cmp "full/$f" "merged/$f"; done

set +e
"$amloc" localize --map "$map" --log "$log" --figures x --figure-format svg > out.txt 2> err.txt
code=$?
set -e
[ "$code" = 2 ] && grep -q -e "--figure-format" err.txt ||
  { echo "--figure-format svg: exit $code"; cat err.txt; exit 1; }
echo "figure formats: ok"
