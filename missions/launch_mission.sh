#!/usr/bin/env bash
#-------------------------------------------------------------------------
# launch_mission.sh: runs one of the missions of this folder headless, in its own run
# folder, on its own port and community, so several runs can go at once. Each mission's
# launch.sh calls it with its .moos file:
#
#   <mission>/launch.sh [WARP] [OPTIONS]
#
#   WARP                 MOOSTimeWarp (default 1); the only numeric argument
#   --lockstep, -l       lock-step time (docs/lockstep.md): the MOOSDB is the clock, the
#                        mission runs as fast as the apps compute, reruns log the same; WARP
#                        is then ignored
#   --seed=N             LockStepSeed: the base of the apps' random draws in lock-step
#   --nogui, -n          accepted for compatibility (these missions never have a viewer)
#   --dir=PATH           run folder (default: a new temporary folder); the mission's files
#                        are copied there and pLogger writes its log folder there
#   --port=N             MOOSDB port (default: a free one)
#   --community=NAME     community name (default: <mission>_<pid>)
#   --max_time=SECS      give up after this much DB_UPTIME (MOOS seconds; default
#                        1200 + 30 x WARP, room for the start-up at high warps)
#   --moos=FILE          another .moos file in place of the mission's own (same name in
#                        the run folder)
#   --bhv=FILE           another .bhv file, copied over the mission's file of that name
#   --just_make, -j      write the run folder and stop
#   --help, -h
#
# Runs pAntler in the background, waits with uMayFinish for MISSION_EVALUATED (posted by
# pMissionEval), then stops pAntler (by its pid; pAntler stops its children), and prints
#   dir=... port=... community=... grade=pass|fail|none finish=...
# SIGTERM or SIGINT stops the mission the same way at once.
# Exit status: 0 when pMissionEval graded the mission pass, 1 on fail, 2 on time-out, on a
# signal, or when the mission could not run.
#-------------------------------------------------------------------------
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${MOOSIVP_BIN:-$here/../build/bin}
bin=$(cd "$bin" 2>/dev/null && pwd || echo "$bin")

moos=${1:?usage: launch_mission.sh MISSION.moos [WARP] [OPTIONS]}
shift
mission_dir=$(cd "$(dirname "$moos")" && pwd)
name=$(basename "$moos" .moos)
warp=1
dir=""
port=""
community="${name}_$$"
max_time=""
bhv=""
just_make=false
lockstep=false
seed=""

for arg in "$@"; do
  case "$arg" in
    --nogui|-n) ;;
    --lockstep|-l) lockstep=true ;;
    --seed=*) seed=${arg#--seed=} ;;
    --dir=*) dir=${arg#--dir=} ;;
    --port=*) port=${arg#--port=} ;;
    --community=*) community=${arg#--community=} ;;
    --max_time=*) max_time=${arg#--max_time=} ;;
    --moos=*) moos=${arg#--moos=} ;;
    --bhv=*) bhv=${arg#--bhv=} ;;
    --just_make|-j) just_make=true ;;
    --help|-h) sed -n '2,35p' "$here/launch_mission.sh" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *)
      if [[ "$arg" =~ ^[0-9]+([.][0-9]+)?$ ]]; then warp=$arg
      else echo "launch.sh: bad argument: $arg (see --help)" >&2; exit 2; fi ;;
  esac
done

# shellcheck source=mission_lib.sh
. "$here/mission_lib.sh"

for p in pAntler MOOSDB uMayFinish; do
  [ -x "$bin/$p" ] || { echo "launch.sh: $bin/$p is missing (build first)" >&2; exit 2; }
done

[ -n "$max_time" ] || max_time=$(awk -v w="$warp" 'BEGIN { printf "%d", 1200 + 30 * w }')
[ -n "$port" ] || port=$(free_port) || { echo "launch.sh: no free port" >&2; exit 2; }

[ -n "$dir" ] || dir=$(mktemp -d "${TMPDIR:-/tmp}/$name.XXXXXX")
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
# The mission's files (behavior files, plug files...), then the ones given instead.
find "$mission_dir" -maxdepth 1 -type f ! -name launch.sh ! -name README.md ! -name '*.moos' \
  -exec cp {} "$dir/" \;
[ -z "$bhv" ] || cp "$bhv" "$dir/$(basename "$bhv")"
# Our copy of the mission file, on our port, community and warp; in lock-step its clock also
# waits for the uMayFinish started below, so every rerun starts from the same state.
{
  if $lockstep; then
    echo "LockStep        = true"
    echo "LockStepWaitFor = uMayFinish"
    [ -z "$seed" ] || echo "LockStepSeed    = $seed"
  fi
  sed -E -e "s/^([[:space:]]*)ServerPort[[:space:]]*=.*/\1ServerPort   = $port/" \
         -e "s/^([[:space:]]*)Community[[:space:]]*=.*/\1Community    = $community/" \
         -e "s/^([[:space:]]*)MOOSTimeWarp[[:space:]]*=.*/\1MOOSTimeWarp = $warp/" \
         "$moos"
} > "$dir/$name.moos"
echo "dir=$dir port=$port community=$community warp=$warp$($lockstep && echo ' lockstep=true')"
$just_make && exit 0

cd "$dir"
# Both children run in the background and the script waits on them with `wait`, which a
# signal interrupts: bash runs a trap only once a foreground child has exited, so a
# foreground uMayFinish would keep SIGTERM/SIGINT waiting until the mission's deadline.
"$bin/pAntler" "$name.moos" > antler.log 2>&1 &
antler_pid=$!
mayfinish_pid=""
stop_mission() {
  trap - INT TERM
  [ -z "$mayfinish_pid" ] || kill -TERM "$mayfinish_pid" 2>/dev/null
  [ -z "$antler_pid" ] || kill -TERM "$antler_pid" 2>/dev/null
  # pAntler stops every app it launched (SIGTERM, then SIGKILL after its grace time).
  wait 2>/dev/null
  antler_pid=""
  mayfinish_pid=""
}
trap 'stop_mission; exit 2' INT TERM
trap 'stop_mission' EXIT

"$bin/uMayFinish" "$name.moos" --max_time="$max_time" > mayfinish.log 2>&1 &
mayfinish_pid=$!
wait "$mayfinish_pid"
finish=$(finish_of $?)
mayfinish_pid=""
stop_mission

grade=$(grade_of results.txt)
echo "dir=$dir port=$port community=$community grade=$grade finish=$finish"
exit_for_grade "$grade"
