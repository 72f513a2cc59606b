#!/bin/bash
# `--shard K/N` and `amloc merge`: three shards of a small active-sensing
# experiment, two of an active-navigation one, two of an active-sensing study,
# two and three of a resolution study and two of a kidnap study over the Intel
# log, merged, give the unsharded run's files byte for byte, apart from what
# each run measured of its machine (the per-run timings of navigation; the times
# and peak RSS of each grid or recovery share, with the plots drawn from them); a
# complete shard rerun does nothing; bad --shard values and shards that do not
# fit together are refused, naming what is wrong.
#
#   check_shards.sh AMLOC MAPS_DIR LOG WORK_DIR
set -euo pipefail
amloc=$1 maps=$2 log=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
cd "$work"

# Runs "$@" expecting exit status $1 and stderr matching $2.
expect_fail() {
  local code=$1 pattern=$2
  shift 2
  set +e
  "$@" > out.txt 2> err.txt
  local got=$?
  set -e
  if [[ $got != "$code" ]] || ! grep -q -e "$pattern" err.txt; then
    echo "expected exit $code and '$pattern' from: $*"; cat err.txt; exit 1
  fi
}

# What a run measures of its machine, as the JSON files name it: times and peak RSS.
measured='"(peak_rss_mb|per_update_ms|first_updates_ms|model_s|total_s)(_vs_cells_slope)?":'
# Compares the JSON files $1 and $2 (written with one field a line) but for measured fields.
cmp_unmeasured_json() { cmp <(grep -Ev "$measured" "$1") <(grep -Ev "$measured" "$2"); }
# Compares the resolutions.csv files $1 and $2 but for their measured columns, 9-13.
cmp_resolutions_csv() {
  [[ $(head -1 "$1" | cut -d, -f9-13) == peak_rss_mb,per_update_ms,first_updates_ms,model_s,total_s ]]
  cmp <(cut -d, -f1-8,14- "$1") <(cut -d, -f1-8,14- "$2")
}

sensing=(experiment active-sensing --map "$maps/corridor.yaml" --runs 5 --steps 6 --xy-res 0.4
         --angles 36 --seed 2)
"$amloc" "${sensing[@]}" --out full > /dev/null 2>&1
for k in 0 1 2; do "$amloc" "${sensing[@]}" --shard "$k/3" --out "s$k" > /dev/null 2> "s$k.txt"; done
grep -q "shard 1/3: run 5/5 (2 of 2 in this shard)" s1.txt
"$amloc" "${sensing[@]}" --shard 1/3 --out s1 2> again.txt
grep -q "shard 1/3 in s1 is complete: nothing to do" again.txt
"$amloc" merge --out merged s2 s0 s1 > /dev/null
diff <(ls full) <(ls merged)
for f in full/*; do cmp "$f" "merged/${f#full/}"; done

expect_fail 2 "--shard: K must be in 0..2" "$amloc" "${sensing[@]}" --shard 3/3 --out x
expect_fail 2 "--shard: expected K/N" "$amloc" "${sensing[@]}" --shard 1 --out x
expect_fail 2 "--shard: N must be >= 1" "$amloc" "${sensing[@]}" --shard 0/0 --out x
expect_fail 3 "missing shard(s) 1/3" "$amloc" merge --out m s0 s2
expect_fail 3 "shard 2/3 given twice: s2 and s2" "$amloc" merge --out m s0 s1 s2 s2
"$amloc" experiment active-sensing --map "$maps/corridor.yaml" --runs 5 --steps 6 --xy-res 0.4 \
  --angles 72 --seed 2 --shard 1/3 --out other > /dev/null 2>&1
expect_fail 3 "shard 1/3 in other does not fit shard 0/3 in s0: option --angles differs" \
  "$amloc" merge --out m s0 other s2
expect_fail 3 "no shard.json" "$amloc" merge --out m s0 full

navigation=(experiment active-navigation --map "$maps/office.yaml" --runs 3 --budget 15
            --xy-res 0.4 --angles 36 --threads 1)
"$amloc" "${navigation[@]}" --out nav_full > /dev/null 2>&1
for k in 0 1; do "$amloc" "${navigation[@]}" --shard "$k/2" --out "n$k" > /dev/null 2>&1; done
"$amloc" merge --out nav_merged n0 n1 > /dev/null
diff <(ls nav_full) <(ls nav_merged)
for f in nav_full/*; do
  case $f in *_decisions.csv | *_summary.json) continue ;; esac  # decision timings differ
  cmp "$f" "nav_merged/${f#nav_full/}"
done
cmp nav_full/summary.json nav_merged/summary.json
study=(study active-sensing --map "$maps/intel/intel.yaml" --log "$log" --runs 3 --readings 8
       --xy-res 0.4 --angles 36)
"$amloc" "${study[@]}" --out study_full > /dev/null 2>&1
for k in 0 1; do "$amloc" "${study[@]}" --shard "$k/2" --out "t$k" > /dev/null 2> "t$k.txt"; done
grep -q "shard 1/2: random from scan" t1.txt
"$amloc" merge --out study_merged t1 t0 > /dev/null
diff <(ls study_full) <(ls study_merged)
for f in study_full/*; do cmp "$f" "study_merged/${f#study_full/}"; done

# Four grids, smallest first; 0.25 m x 36 is over the memory limit (a refused row).
resolutions=(study resolutions --map "$maps/intel/intel.yaml" --log "$log" --xy-res 0.5,0.25
             --angles 12,36 --max-steps 8 --memory-limit-gb 0.004)
"$amloc" "${resolutions[@]}" --out res_full > /dev/null 2>&1
grep -q ",refused," res_full/resolutions.csv
for n in 2 3; do
  dirs=()
  for ((k = 0; k < n; ++k)); do
    "$amloc" "${resolutions[@]}" --shard "$k/$n" --out "r${n}_$k" > "r${n}_$k.txt" 2>&1
    dirs+=("r${n}_$k")
  done
  "$amloc" merge --out "res_merged$n" "${dirs[@]}" > /dev/null
  diff <(ls res_full) <(ls "res_merged$n")
  for f in res_full/*; do
    case $f in
      *_vs_cells.png) ;;  # drawn from the measured times and peak RSS
      *.csv) cmp_resolutions_csv "$f" "res_merged$n/${f#res_full/}" ;;
      *.json) cmp_unmeasured_json "$f" "res_merged$n/${f#res_full/}" ;;
      *) cmp "$f" "res_merged$n/${f#res_full/}" ;;
    esac
  done
done
grep -q "shard 1/3 done" r3_1.txt
"$amloc" "${resolutions[@]}" --shard 1/3 --out r3_1 2> again.txt
grep -q "shard 1/3 in r3_1 is complete: nothing to do" again.txt
expect_fail 3 "missing shard(s) 1/3 of study resolutions" "$amloc" merge --out m r3_0 r3_2
expect_fail 3 "shard 1/3 in s1 does not fit shard 0/2 in r2_0: the command differs" \
  "$amloc" merge --out m r2_0 s1
expect_fail 3 "more shards (5) than grids (--xy-res x --angles) (4)" \
  "$amloc" "${resolutions[@]}" --shard 0/5 --out x

kidnap=(study kidnap --map "$maps/intel/intel.yaml" --log "$log" --first 0:12 --second 35:47
        --xy-res 0.4 --angles 36 --recovery 0,0.05)
"$amloc" "${kidnap[@]}" --out kid_full > kid_full.txt 2>&1
for k in 0 1; do "$amloc" "${kidnap[@]}" --shard "$k/2" --out "k$k" > /dev/null 2>&1; done
"$amloc" merge --out kid_merged k1 k0 > kid_merged.txt
diff <(ls kid_full) <(ls kid_merged)
for f in kid_full/*; do
  case $f in
    *.json) cmp_unmeasured_json "$f" "kid_merged/${f#kid_full/}" ;;
    *) cmp "$f" "kid_merged/${f#kid_full/}" ;;
  esac
done
# merge prints the unsharded study's line per share (the times apart).
untimed() { grep "^recovery" "$1" | sed 's/, [0-9.]* s (.*//'; }
[[ $(untimed kid_full.txt | wc -l) == 2 ]]
diff <(untimed kid_full.txt) <(untimed kid_merged.txt)
echo "shards merged byte for byte"
