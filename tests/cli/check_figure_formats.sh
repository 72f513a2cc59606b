#!/bin/bash
# --figure-format: belief pictures, the strip, navigation pictures and plots as
# PDF or SVG (vectors for LaTeX) instead of PNG; a sharded experiment merged
# draws the same bytes as the unsharded run; an unknown format is refused.
#
#   check_figure_formats.sh AMLOC MAPS_DIR MAP LOG WORK_DIR
set -euo pipefail
amloc=$1 maps=$2 map=$3 log=$4 work=$5
rm -rf "$work"
mkdir -p "$work"
cd "$work"

# Fail unless every file named is a document of format $1 (pdf or svg).
is_format() {
  local format=$1
  shift
  for f in "$@"; do
    if [ "$format" = pdf ]; then
      [ "$(head -c 5 "$f")" = "%PDF-" ] || { echo "$f: not a PDF"; exit 1; }
    else
      head -c 400 "$f" | grep -q '<svg ' && tail -c 20 "$f" | grep -q '</svg>' ||
        { echo "$f: not an SVG document"; exit 1; }
    fi
  done
}
# Fail if a folder holds a PNG.
no_png() { if compgen -G "$1/*.png" > /dev/null; then echo "$1 holds PNGs"; exit 1; fi; }

for format in pdf svg; do
  "$amloc" localize --map "$map" --log "$log" --xy-res 0.4 --angles 36 --max-steps 4 --quiet \
    --figures "pictures_$format" --figure-format "$format" --strip 1,last > /dev/null
  is_format "$format" "pictures_$format"/{belief_00001,belief_00004,strip}."$format"
  no_png "pictures_$format"

  "$amloc" navigate --map "$maps/office.yaml" --seed 1 --budget 20 --figure-decisions 1 \
    --figures "nav_$format" --figure-format "$format" > /dev/null 2>&1
  is_format "$format" "nav_$format"/{path,decision_01_belief,decision_01_objective}."$format"
  no_png "nav_$format"

  sensing=(experiment active-sensing --map "$maps/corridor.yaml" --runs 2 --steps 4 --xy-res 0.4
           --angles 36 --figure-format "$format")
  "$amloc" "${sensing[@]}" --out "full_$format" > full.txt 2> /dev/null
  grep -q "{entropy,error_xy,error_theta}.$format" full.txt
  plots=(entropy."$format" error_xy."$format" error_theta."$format")
  (cd "full_$format" && is_format "$format" "${plots[@]}")
  no_png "full_$format"
  for k in 0 1; do "$amloc" "${sensing[@]}" --shard "$k/2" --out "s${k}_$format" > /dev/null 2>&1; done
  "$amloc" merge --out "merged_$format" "s0_$format" "s1_$format" > /dev/null 2>&1
  for f in "${plots[@]}"; do cmp "full_$format/$f" "merged_$format/$f"; done
done

set +e
"$amloc" localize --map "$map" --log "$log" --figures x --figure-format eps > out.txt 2> err.txt
code=$?
set -e
[ "$code" = 2 ] && grep -q -e "--figure-format" err.txt ||
  { echo "--figure-format eps: exit $code"; cat err.txt; exit 1; }
echo "figure formats: ok"
