#!/usr/bin/env bash
# Alpha mission benchmark: wall-clock time of the whole headless mission (launch.sh: launch,
# deploy, survey twice, return, grade, shut-down) at warp 20 and at rising warps up to the
# highest one that still passes; and, at warp 20, the wall time from launch to the helm's
# first DESIRED_HEADING (and to its first decision with a non-zero DESIRED_SPEED, which
# waits for pAutoPoke, launched last), and from pAutoPoke's DEPLOY to that first heading.
# Prints key=value lines.
#   tests/bench/missions/alpha_bench.sh [WARPS...]   (default: 100 200 400 800 1600)
set -uo pipefail
# shellcheck source=../bench_env.sh
. "$(dirname "$0")/../bench_env.sh"
launch=$root/missions/s1_alpha/launch.sh
warps=("$@")
((${#warps[@]})) || warps=(100 200 400 800 1600)
work=$(mktemp -d "${TMPDIR:-/tmp}/alpha_bench.XXXXXX")
trap 'rm -rf "$work"' EXIT

# run WARP -> sets wall, rc, dir
run() {
  dir="$work/w$1"
  local t0; t0=$(now)
  "$launch" "$1" --nogui --dir="$dir" > "$work/out_$1.txt" 2>&1
  rc=$?
  wall=$(since "$t0")
  launch_t0=$t0
}

echo "machine_cores=$(nproc)"
run 20
printf 'alpha_warp20_wall_s=%.2f\nalpha_warp20_pass=%s\n' "$wall" "$([ $rc -eq 0 ] && echo true || echo false)"
alog=$(ls "$dir"/ALPHA_*/*.alog 2>/dev/null | head -1)
if [ -n "$alog" ]; then
  logstart=$(awk '$1 == "%%" && $2 == "LOGSTART" { print $3; exit }' "$alog")
  first_hdg=$("$bin/aloggrep" "$alog" DESIRED_HEADING -s -q --first --format=time)
  first_spd=$("$bin/aloggrep" "$alog" DESIRED_SPEED -s -q --format=time:val |
    awk '$2 + 0 > 0 { print $1; exit }')
  # Log times are MOOS seconds after LOGSTART, which is warped Unix time (Unix time x warp).
  [ -n "$first_hdg" ] && printf 'alpha_launch_to_first_desired_heading_s=%.3f\n' \
    "$(echo "($logstart + $first_hdg) / 20 - $launch_t0" | bc -l)"
  deploy=$("$bin/aloggrep" "$alog" DEPLOY -s -q --format=time:src:val |
    awk '$2 == "pAutoPoke" && $3 == "true" { print $1; exit }')
  [ -n "$first_hdg" ] && [ -n "$deploy" ] && printf 'alpha_deploy_to_first_desired_heading_s=%.3f\n' \
    "$(echo "($first_hdg - $deploy) / 20" | bc -l)"
  [ -n "$first_spd" ] && printf 'alpha_launch_to_first_moving_decision_s=%.3f\n' \
    "$(echo "($logstart + $first_spd) / 20 - $launch_t0" | bc -l)"
fi

best=none
best_wall=0
for w in "${warps[@]}"; do
  run "$w"
  printf 'alpha_warp%s_wall_s=%.2f\nalpha_warp%s_pass=%s\n' "$w" "$wall" "$w" \
    "$([ $rc -eq 0 ] && echo true || echo false)"
  [ $rc -eq 0 ] || break
  best=$w
  best_wall=$wall
done
echo "alpha_highest_passing_warp=$best"
printf 'alpha_highest_passing_warp_wall_s=%.2f\n' "$best_wall"
