#!/usr/bin/env bash
#-------------------------------------------------------------------------
# launch.sh: the fleet mission, headless: a shoreside and two vehicles (abe, ben), three MOOS
# communities on this host, each on its own free ports, linked by pShare and the uField
# brokers; several runs can go at once.
#
#   ./launch.sh [WARP] [OPTIONS]
#
#   WARP                 MOOSTimeWarp (default 1); the only numeric argument
#   --nogui, -n          accepted for compatibility (this mission never has a viewer)
#   --dir=PATH           run folder (default: a new temporary folder)
#   --max_time=SECS      give up after this much shoreside DB_UPTIME (default 1200 + 30 x WARP)
#   --udpm               pShare over LCM UDP multicast (needs a multicast route); the default
#                        is LCM's tcpq through a pShareHub of this run, which needs none
#   --just_make, -j      write the run folder's mission files and stop
#   --help, -h
#
# Writes targ_shoreside.moos, targ_abe.moos, targ_ben.moos and their .bhv files with nsplug,
# runs one pAntler per community in the background, waits with uMayFinish for the
# shoreside's MISSION_EVALUATED, then stops everything it started (also on SIGTERM/SIGINT),
# and prints
#   dir=... ports=... grade=pass|fail|none finish=...
# Exit status: 0 when pMissionEval graded the mission pass, 1 on fail, 2 otherwise.
#-------------------------------------------------------------------------
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${MOOSIVP_BIN:-$here/../../build/bin}
bin=$(cd "$bin" 2>/dev/null && pwd || echo "$bin")
# shellcheck source=../mission_lib.sh
. "$here/../mission_lib.sh"

warp=1
dir=""
max_time=""
udpm=false
just_make=false
for arg in "$@"; do
  case "$arg" in
    --nogui|-n) ;;
    --dir=*) dir=${arg#--dir=} ;;
    --max_time=*) max_time=${arg#--max_time=} ;;
    --udpm) udpm=true ;;
    --just_make|-j) just_make=true ;;
    --help|-h) sed -n '2,25p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *)
      if [[ "$arg" =~ ^[0-9]+([.][0-9]+)?$ ]]; then warp=$arg
      else echo "launch.sh: bad argument: $arg (see --help)" >&2; exit 2; fi ;;
  esac
done
for p in nsplug pAntler MOOSDB uMayFinish pShare pShareHub; do
  [ -x "$bin/$p" ] || { echo "launch.sh: $bin/$p is missing (build first)" >&2; exit 2; }
done
[ -n "$max_time" ] || max_time=$(awk -v w="$warp" 'BEGIN { printf "%d", 1200 + 30 * w }')
mapfile -t ports < <(free_ports 7) && ((${#ports[@]} == 7)) ||
  { echo "launch.sh: no free ports" >&2; exit 2; }
shore_db=${ports[0]} shore_share=${ports[1]}
abe_db=${ports[2]} abe_share=${ports[3]} ben_db=${ports[4]} ben_share=${ports[5]}
hub=${ports[6]}

[ -n "$dir" ] || dir=$(mktemp -d "${TMPDIR:-/tmp}/fleet.XXXXXX")
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)
# nsplug warns about the helm's own $(PX)-style flag macros, which it leaves alone.
plug() { "$bin/nsplug" "$here/$1" "$dir/$2" -f "${@:3}" >> "$dir/nsplug.log" 2>&1 || exit 2; }
plug meta_shoreside.moos targ_shoreside.moos WARP="$warp" MOOS_PORT="$shore_db" \
  PSHARE_PORT="$shore_share"
vehicle() {  # name db share start color survey home
  plug meta_vehicle.moos "targ_$1.moos" VNAME="$1" WARP="$warp" MOOS_PORT="$2" \
    PSHARE_PORT="$3" SHORE_PSHARE="$shore_share" START_POS="$4" COLOR="$5"
  plug meta_vehicle.bhv "targ_$1.bhv" VNAME="$1" SURVEY="$6" HOME="$7"
}
vehicle abe "$abe_db" "$abe_share" "x=0,y=0,heading=180" yellow "20,-30:20,-100:60,-100" "0,0"
vehicle ben "$ben_db" "$ben_share" "x=100,y=0,heading=180" red "120,-30:120,-100:80,-100" "100,0"
echo "dir=$dir ports=$shore_db,$abe_db,$ben_db warp=$warp"
$just_make && exit 0

cd "$dir"
pids=()
stop_all() {
  trap - INT TERM
  # uMayFinish first, then the pAntlers (each stops the apps it launched), the hub last.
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
  hub_pid=$!
  for _ in $(seq 100); do
    grep -q 'listening' hub.log 2>/dev/null && break
    kill -0 "$hub_pid" 2>/dev/null || break
    sleep 0.05
  done
  grep -q 'listening' hub.log || { echo "launch.sh: pShareHub did not start:"; cat hub.log; exit 2; }
  export PSHARE_TRANSPORT="tcpq://127.0.0.1:$hub"
fi
for community in shoreside abe ben; do
  "$bin/pAntler" "targ_$community.moos" > "antler_$community.log" 2>&1 &
  pids=("$!" "${pids[@]}")
done
"$bin/uMayFinish" targ_shoreside.moos --max_time="$max_time" > mayfinish.log 2>&1 &
mayfinish_pid=$!
pids=("$mayfinish_pid" "${pids[@]}")
[ -z "${hub_pid:-}" ] || pids+=("$hub_pid")
wait "$mayfinish_pid"
finish_rc=$?
case $finish_rc in
  0) finish=evaluated ;;
  1) finish=timed_out ;;
  *) finish=error_$finish_rc ;;
esac
stop_all

grade=$(grade_of results.txt)
echo "dir=$dir ports=$shore_db,$abe_db,$ben_db grade=$grade finish=$finish"
case $grade in
  pass) exit 0 ;;
  fail) exit 1 ;;
  *) exit 2 ;;
esac
