#!/bin/bash
# The README's gallery commands (docs/gallery/make_gallery.sh) still make every
# committed figure, each a PNG of the committed one's size.
#
#   check_gallery.sh AMLOC REPO WORK_DIR
set -euo pipefail
amloc=$1 repo=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
bash "$repo/docs/gallery/make_gallery.sh" "$amloc" "$work" 2> "$work/stderr.txt"
# Prints "WIDTH HEIGHT" of a PNG from its IHDR chunk.
png_size() {
  [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] ||
    { echo "$1: not a PNG" >&2; return 1; }
  od -An -tu1 -j16 -N8 "$1" |
    awk '{print ($1 * 16777216 + $2 * 65536 + $3 * 256 + $4), ($5 * 16777216 + $6 * 65536 + $7 * 256 + $8)}'
}
count=0
for committed in "$repo"/docs/gallery/*.png; do
  name=$(basename "$committed")
  made="$work/$name"
  [ -f "$made" ] || { echo "the gallery commands did not make $name"; exit 1; }
  want=$(png_size "$committed") got=$(png_size "$made")
  [ "$want" = "$got" ] || { echo "$name: $got, the committed figure is $want"; exit 1; }
  echo "$name: $got"
  count=$((count + 1))
done
[ "$count" -ge 4 ] || { echo "only $count gallery figures"; exit 1; }
