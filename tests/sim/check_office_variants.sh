#!/bin/bash
# Generated office floors (maps/make_maps.py --office-variant N) keep the bundled
# office's rules: no corridor or doorway pose sees any furniture, and the bare
# floor is point-symmetric; the variants differ from the office and each other.
#
#   check_office_variants.sh SIM_TEST MAKE_MAPS WORK_DIR
set -euo pipefail
sim_test=$1 make_maps=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
for v in 1 2 3; do
  python3 "$make_maps" --office-variant "$v" "$work"
  python3 "$make_maps" --office-variant "$v" "$work/again"
  cmp "$work/office_v$v.pgm" "$work/again/office_v$v.pgm"  # the seed decides it all
  AMLOC_OFFICE_MAP="$work/office_v$v" "$sim_test" --warn NoTests \
    "No pose in the corridor or a doorway sees*,Without its furniture the office floor*"
done
# (`! cmp` would not stop the script under set -e: test and exit instead.)
for other in "$work/office_v2.pgm" "$(dirname "$make_maps")/office.pgm"; do
  if cmp -s "$work/office_v1.pgm" "$other"; then echo "office_v1 is $other"; exit 1; fi
done
echo "office variants: ok"
