#!/usr/bin/env bash
#-------------------------------------------------------------------------
# launch.sh: the COLREGS mission, headless: a shoreside and two vehicles (abe, ben) on this
# host, each community on its own free ports, linked by pShare and the uField brokers.
#
#   ./launch.sh [WARP] [OPTIONS]
#
#   WARP                 MOOSTimeWarp (default 1); the only numeric argument
#   --nogui, -n          accepted for compatibility (this mission never has a viewer)
#   --dir=PATH           run folder (default: a new temporary folder)
#   --max_time=SECS      give up after this much shoreside DB_UPTIME (default 1200 + 30 x WARP)
#   --udpm               pShare over LCM UDP multicast (needs a multicast route); the default
#                        is LCM's tcpq through a pShareHub of this run
#   --just_make, -j      write the run folder's mission files and stop
#   --help, -h
#
# Leg 1 puts the vehicles head-on (abe north from (0,-100), ben south from (0,100)); leg 2
# has ben, faster, overtake abe from astern on the way north. Waits with uMayFinish for the
# shoreside's MISSION_EVALUATED, stops everything it started (also on SIGTERM/SIGINT) and
# prints
#   dir=... ports=... grade=pass|fail|none finish=...
# Exit status: 0 when pMissionEval graded the mission pass, 1 on fail, 2 otherwise.
#-------------------------------------------------------------------------
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${MOOSIVP_BIN:-$here/../../build/bin}
bin=$(cd "$bin" 2>/dev/null && pwd || echo "$bin")
# shellcheck source=../mission_lib.sh
. "$here/../mission_lib.sh"

warp=1 dir="" max_time="" udpm=false just_make=false
for arg in "$@"; do
  case "$arg" in
    --nogui|-n) ;;
    --dir=*) dir=${arg#--dir=} ;;
    --max_time=*) max_time=${arg#--max_time=} ;;
    --udpm) udpm=true ;;
    --just_make|-j) just_make=true ;;
    --help|-h) sed -n '2,23p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) [[ "$arg" =~ ^[0-9]+([.][0-9]+)?$ ]] && warp=$arg ||
         { echo "launch.sh: bad argument: $arg (see --help)" >&2; exit 2; } ;;
  esac
done
for p in nsplug pAntler MOOSDB uMayFinish pShare pShareHub pContactMgrV20 uFldCollisionDetect; do
  [ -x "$bin/$p" ] || { echo "launch.sh: $bin/$p is missing (build first)" >&2; exit 2; }
done
[ -n "$max_time" ] || max_time=$(awk -v w="$warp" 'BEGIN { printf "%d", 1200 + 30 * w }')
mapfile -t ports < <(free_ports 7) && ((${#ports[@]} == 7)) ||
  { echo "launch.sh: no free ports" >&2; exit 2; }
read -r shore_db shore_share abe_db abe_share ben_db ben_share hub <<< "${ports[*]}"

[ -n "$dir" ] || dir=$(mktemp -d "${TMPDIR:-/tmp}/colregs.XXXXXX")
mkdir -p "$dir" && dir=$(cd "$dir" && pwd)
plug() { "$bin/nsplug" "$here/$1" "$dir/$2" -f "${@:3}" >> "$dir/nsplug.log" 2>&1 || exit 2; }
plug meta_shoreside.moos targ_shoreside.moos WARP="$warp" MOOS_PORT="$shore_db" \
  PSHARE_PORT="$shore_share"
# name db share start color leg1 speed1 leg2 speed2
vehicle() {
  plug meta_vehicle.moos "targ_$1.moos" VNAME="$1" WARP="$warp" MOOS_PORT="$2" \
    PSHARE_PORT="$3" SHORE_PSHARE="$shore_share" START_POS="$4" COLOR="$5"
  plug meta_vehicle.bhv "targ_$1.bhv" VNAME="$1" LEG1="$6" SPEED1="$7" LEG2="$8" SPEED2="$9"
}
vehicle abe "$abe_db" "$abe_share" "x=0,y=-100,heading=0" yellow "0,100" 2.0 "0,300" 0.7
vehicle ben "$ben_db" "$ben_share" "x=0,y=100,heading=180" red "0,-100" 2.0 "0,400" 2.5
echo "dir=$dir ports=$shore_db,$abe_db,$ben_db warp=$warp"
$just_make && exit 0

cd "$dir"
pids=()
stop_all() {
  trap - INT TERM
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null; done
  wait 2>/dev/null
  pids=()
}
trap 'stop_all; exit 2' INT TERM
trap 'stop_all' EXIT
if $udpm; then
  export PSHARE_TRANSPORT=udpm
else
  "$bin/pShareHub" --port="$hub" > hub.log 2>&1 &
  pids+=("$!")
  for _ in $(seq 100); do grep -q 'listening' hub.log 2>/dev/null && break; sleep 0.05; done
  grep -q 'listening' hub.log || { echo "launch.sh: pShareHub did not start:"; cat hub.log; exit 2; }
  export PSHARE_TRANSPORT="tcpq://127.0.0.1:$hub"
fi
# The pAntlers and uMayFinish go first in the stop order (each pAntler stops its apps), the
# hub last.
for community in shoreside abe ben; do
  "$bin/pAntler" "targ_$community.moos" > "antler_$community.log" 2>&1 &
  pids=("$!" "${pids[@]}")
done
"$bin/uMayFinish" targ_shoreside.moos --max_time="$max_time" > mayfinish.log 2>&1 &
mayfinish_pid=$!
pids=("$mayfinish_pid" "${pids[@]}")
wait "$mayfinish_pid"
case $? in
  0) finish=evaluated ;;
  1) finish=timed_out ;;
  *) finish=error ;;
esac
stop_all
grade=$(grade_of results.txt)
echo "dir=$dir ports=$shore_db,$abe_db,$ben_db grade=$grade finish=$finish"
[ "$grade" = pass ] && exit 0
[ "$grade" = fail ] && exit 1
exit 2
