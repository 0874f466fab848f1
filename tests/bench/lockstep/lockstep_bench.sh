#!/usr/bin/env bash
# Lock-step benchmarks (docs/lockstep.md; figures in docs/benchmarks.md, "Lock-step"). Each
# figure beside a baseline run in the same invocation, since the machine is shared:
#   - our Alpha in lock-step (missions/s1_alpha/launch.sh --lockstep): wall seconds, the
#     simulated seconds it covered, wall seconds per 600 s of mission; the baseline is the same
#     mission at warp 20 on the wall clock;
#   - pMissionMatrix: missions per minute for 8 lock-step Alphas with K = 1, 2, 4 at a time;
#   - uPlayback: a 1 GB log (copies of the lock-step Alpha's own log end to end) replayed
#     into a MOOSDB as fast as possible (--speed=0): seconds, entries and MB per second;
#     the baseline is reading the file once (wc -l).
# Prints key=value lines.
#   tests/bench/lockstep/lockstep_bench.sh [--quick]   (--quick: 2 runs at K=2, a 20 MB log)
set -uo pipefail
# shellcheck source=../bench_env.sh
. "$(dirname "$0")/../bench_env.sh"
launch=$root/missions/s1_alpha/launch.sh
quick=false
[ "${1:-}" = --quick ] && quick=true
work=$(mktemp -d "${TMPDIR:-/tmp}/lockstep_bench.XXXXXX")
db_pid=
cleanup() {
  [ -n "$db_pid" ] && kill "$db_pid" 2> /dev/null && wait "$db_pid" 2> /dev/null
  rm -rf "$work"
}
trap cleanup EXIT

fail() {
  echo "lockstep_bench: $*" >&2
  exit 1
}

# alpha NAME ARGS... -> sets wall, pass, alog
alpha() {
  local name=$1 t0
  shift
  t0=$(now)
  "$launch" "$@" --nogui --dir="$work/$name" > "$work/$name.out" 2>&1
  local rc=$?
  wall=$(since "$t0")
  pass=$([ $rc -eq 0 ] && echo true || echo false)
  alog=$(ls "$work/$name"/ALPHA_*/*.alog 2> /dev/null | head -1)
}

echo "machine_cores=$(nproc)"

alpha lockstep --lockstep
[ -n "$alog" ] || fail "the lock-step Alpha wrote no log: $(cat "$work/lockstep.out")"
sim=$(tail -1 "$alog" | awk '{ print $1 }')
lockstep_wall=$wall
lockstep_alog=$alog
printf 'alpha_lockstep_wall_s=%.2f\nalpha_lockstep_pass=%s\nalpha_lockstep_sim_s=%.1f\n' \
  "$wall" "$pass" "$sim"
printf 'alpha_lockstep_wall_s_per_600_sim_s=%.2f\n' "$(echo "$wall * 600 / $sim" | bc -l)"
if ! $quick; then
  alpha warp20 20
  printf 'alpha_warp20_wall_s=%.2f\nalpha_warp20_pass=%s\n' "$wall" "$pass"
  printf 'alpha_lockstep_speedup_over_warp20=%.1f\n' "$(echo "$wall / $lockstep_wall" | bc -l)"
fi

runs=8 jobs=(1 2 4)
$quick && runs=2 jobs=(2)
for k in "${jobs[@]}"; do
  "$bin/pMissionMatrix" "$root/missions/s1_alpha" --runs=$runs --jobs="$k" --arg=--lockstep \
    --out="$work/matrix_$k" --no_progress > "$work/matrix_$k.out" 2>&1
  rc=$?
  per_min=$(awk '/missions per minute/ { print $1 }' "$work/matrix_$k.out")
  passed=$(grep -oE '[0-9]+ pass' "$work/matrix_$k.out" | tail -1 | cut -d' ' -f1)
  [ -n "$per_min" ] || fail "pMissionMatrix (K=$k) printed no throughput: $(tail -5 "$work/matrix_$k.out")"
  printf 'matrix_k%s_missions_per_minute=%s\nmatrix_k%s_passed=%s/%s\nmatrix_k%s_exit=%s\n' \
    "$k" "$per_min" "$k" "${passed:-0}" "$runs" "$k" "$rc"
done

mb=1000
$quick && mb=20
"$bin/write_tiled_alog" "$lockstep_alog" "$work/big.alog" $mb > /dev/null || fail "write_tiled_alog"
bytes=$(stat -c %s "$work/big.alog")
t0=$(now)
entries=$(wc -l < "$work/big.alog")
read_s=$(since "$t0")
"$bin/MOOSDB" --moos_port=0 --moos_community=replay > "$work/db.out" 2>&1 &
db_pid=$!
port=
for _ in $(seq 100); do
  port=$(grep -oE 'listening on port [0-9]+' "$work/db.out" | awk '{ print $4 }')
  [ -n "$port" ] && break
  sleep 0.05 # the DB's start-up line is all there is to wait on
done
[ -n "$port" ] || fail "the MOOSDB did not start: $(cat "$work/db.out")"
t0=$(now)
"$bin/uPlayback" "$work/big.alog" --port="$port" --speed=0 --quiet > "$work/playback.out" 2>&1 ||
  fail "uPlayback: $(cat "$work/playback.out")"
replay_s=$(since "$t0")
printf 'replay_log_mb=%.0f\nreplay_log_lines=%s\nreplay_wall_s=%.2f\n' \
  "$(echo "$bytes / 1000000" | bc -l)" "$entries" "$replay_s"
printf 'replay_lines_per_s=%.0f\nreplay_mb_per_s=%.1f\n' \
  "$(echo "$entries / $replay_s" | bc -l)" "$(echo "$bytes / 1000000 / $replay_s" | bc -l)"
printf 'read_once_wall_s=%.2f\nreplay_over_read_once=%.1f\n' "$read_s" \
  "$(echo "$replay_s / $read_s" | bc -l)"
