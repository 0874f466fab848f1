#!/usr/bin/env bash
#-------------------------------------------------------------------------
# launch_fleet.sh: runs one of the fleet missions of this folder headless: a shoreside and
# the vehicles of the mission's vehicles.txt, one MOOS community each on this host, each on
# its own free ports, linked by pShare and the uField brokers; several runs can go at once.
# Each fleet mission's launch.sh calls it with its folder:
#
#   <mission>/launch.sh [WARP] [OPTIONS]
#
#   WARP                 MOOSTimeWarp (default 1); the only numeric argument
#   --nogui, -n          accepted for compatibility (these missions never have a viewer)
#   --dir=PATH           run folder (default: a new temporary folder)
#   --max_time=SECS      give up after this much shoreside DB_UPTIME (default 1200 + 30 x WARP)
#   --udpm               pShare over LCM UDP multicast (needs a multicast route); the default
#                        is LCM's tcpq through a pShareHub of this run, which needs none
#   --just_make, -j      write the run folder's mission files and stop
#   --help, -h
#
# The mission folder holds meta_shoreside.moos, meta_vehicle.moos, meta_vehicle.bhv and
# vehicles.txt: a line per vehicle, "name start_pos color MACRO=value...", the macros for
# its meta_vehicle.bhv. Writes targ_shoreside.moos and targ_<name>.moos/.bhv with nsplug,
# runs one pAntler per community in the background, waits with uMayFinish for the
# shoreside's MISSION_EVALUATED, then stops everything it started (also on SIGTERM/SIGINT),
# and prints
#   dir=... ports=<shoreside DB>,<each vehicle's DB> grade=pass|fail|none finish=...
# Exit status: 0 when pMissionEval graded the mission pass, 1 on fail, 2 otherwise.
#-------------------------------------------------------------------------
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${MOOSIVP_BIN:-$here/../build/bin}
bin=$(cd "$bin" 2>/dev/null && pwd || echo "$bin")
# shellcheck source=mission_lib.sh
. "$here/mission_lib.sh"

mission=$(cd "${1:?usage: launch_fleet.sh MISSION_DIR [WARP] [OPTIONS]}" && pwd)
shift
warp=1 dir="" max_time="" udpm=false just_make=false
for arg in "$@"; do
  case "$arg" in
    --nogui|-n) ;;
    --dir=*) dir=${arg#--dir=} ;;
    --max_time=*) max_time=${arg#--max_time=} ;;
    --udpm) udpm=true ;;
    --just_make|-j) just_make=true ;;
    --help|-h)
      sed -n '2,/^[^#]/s/^# \{0,1\}//p' "$mission/launch.sh"
      sed -n '9,26p' "$0" | sed 's/^# \{0,1\}//'
      exit 0 ;;
    *) [[ "$arg" =~ ^[0-9]+([.][0-9]+)?$ ]] && warp=$arg ||
         { echo "launch.sh: bad argument: $arg (see --help)" >&2; exit 2; } ;;
  esac
done

# The vehicles: name, start, color and the .bhv macros of each.
names=() starts=() colors=() macros=()
while read -r name start color rest; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  names+=("$name") starts+=("$start") colors+=("$color") macros+=("$rest")
done < "$mission/vehicles.txt"
((${#names[@]})) || { echo "launch.sh: no vehicles in $mission/vehicles.txt" >&2; exit 2; }

# Every program a Run line names, and the ones this script runs itself.
programs=$(sed -n 's/^[[:space:]]*Run[[:space:]]*=[[:space:]]*\([A-Za-z0-9_]*\).*/\1/p' \
  "$mission"/meta_*.moos | sort -u)
for p in nsplug pAntler uMayFinish pShareHub $programs; do
  [ -x "$bin/$p" ] || { echo "launch.sh: $bin/$p is missing (build first)" >&2; exit 2; }
done
[ -n "$max_time" ] || max_time=$(awk -v w="$warp" 'BEGIN { printf "%d", 1200 + 30 * w }')
n_ports=$((3 + 2 * ${#names[@]}))
mapfile -t ports < <(free_ports $n_ports) && ((${#ports[@]} == n_ports)) ||
  { echo "launch.sh: no free ports" >&2; exit 2; }
shore_db=${ports[0]} shore_share=${ports[1]} hub=${ports[2]}

[ -n "$dir" ] || dir=$(mktemp -d "${TMPDIR:-/tmp}/$(basename "$mission").XXXXXX")
mkdir -p "$dir" && dir=$(cd "$dir" && pwd)
# nsplug warns about the helm's own $(PX)-style flag macros, which it leaves alone.
plug() { "$bin/nsplug" "$mission/$1" "$dir/$2" -f "${@:3}" >> "$dir/nsplug.log" 2>&1 || exit 2; }
plug meta_shoreside.moos targ_shoreside.moos WARP="$warp" MOOS_PORT="$shore_db" \
  PSHARE_PORT="$shore_share"
db_ports=$shore_db
for i in "${!names[@]}"; do
  v=${names[$i]} db=${ports[$((3 + 2 * i))]} share=${ports[$((4 + 2 * i))]}
  plug meta_vehicle.moos "targ_$v.moos" VNAME="$v" WARP="$warp" MOOS_PORT="$db" \
    PSHARE_PORT="$share" SHORE_PSHARE="$shore_share" START_POS="${starts[$i]}" \
    COLOR="${colors[$i]}"
  # shellcheck disable=SC2086 # the macros are words: MACRO=value...
  plug meta_vehicle.bhv "targ_$v.bhv" VNAME="$v" ${macros[$i]}
  db_ports+=,$db
done
echo "dir=$dir ports=$db_ports warp=$warp"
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
  pids=("$!")
  for _ in $(seq 100); do  # its "listening" line is what there is to wait on
    grep -q 'listening' hub.log 2>/dev/null && break
    kill -0 "${pids[0]}" 2>/dev/null || break
    sleep 0.05
  done
  grep -q 'listening' hub.log || { echo "launch.sh: pShareHub did not start:"; cat hub.log; exit 2; }
  export PSHARE_TRANSPORT="tcpq://127.0.0.1:$hub"
fi
for community in shoreside "${names[@]}"; do
  "$bin/pAntler" "targ_$community.moos" > "antler_$community.log" 2>&1 &
  pids=("$!" "${pids[@]}")
done
"$bin/uMayFinish" targ_shoreside.moos --max_time="$max_time" > mayfinish.log 2>&1 &
mayfinish_pid=$!
pids=("$mayfinish_pid" "${pids[@]}")
wait "$mayfinish_pid"
finish=$(finish_of $?)
stop_all

grade=$(grade_of results.txt)
echo "dir=$dir ports=$db_ports grade=$grade finish=$finish"
exit_for_grade "$grade"
