#!/usr/bin/env bash
# The Alpha mission (guide ch. 3), headless, at MOOSTimeWarp 20: installs what is missing
# and builds only what the mission runs (scripts/setup.sh alpha), runs missions/s1_alpha in a temporary folder on a free port,
# then reads the .alog with aloggrep and prints the grade pMissionEval gave, each waypoint
# hit (the point, where the vehicle was, how far) and the arrival home.
# Exit status 0 on PASS. Usage: scripts/alpha.sh [WARP]  (default 20)
# ALPHA_SKIP_SETUP=1 skips the set-up and uses build/ as it is.
set -uo pipefail
cd "$(dirname "$0")/.."
warp=${1:-20}
setup_log=$(mktemp)
if [ -n "${ALPHA_SKIP_SETUP:-}" ]; then
  :  # ALPHA_SKIP_SETUP=1: use the build as it is
elif ! scripts/setup.sh alpha >"$setup_log" 2>&1; then
  tail -40 "$setup_log"; echo "alpha: set-up failed (full log: $setup_log)"; exit 1
fi
rm -f "$setup_log"
bin=$PWD/build/bin
work=$(mktemp -d "${TMPDIR:-/tmp}/alpha.XXXXXX")

echo "Alpha mission at MOOSTimeWarp $warp in $work"
start=$(date +%s.%N)
MOOSIVP_BIN=$bin missions/s1_alpha/launch.sh "$warp" --nogui --dir="$work" --max_time=1800
launch_rc=$?
end=$(date +%s.%N)

alog=$(ls "$work"/ALPHA_*/*.alog 2>/dev/null | head -1)
if [ -z "$alog" ]; then
  echo "FAIL: no .alog was written (see $work/antler.log)"; exit 1
fi
grade=$("$bin/aloggrep" "$alog" MISSION_RESULT -q --v --final)
grade=${grade:-none}

# Waypoint hits: WPT_HIT (the point) is followed by WPT_HIT_POS (the vehicle's position).
report=$("$bin/aloggrep" "$alog" WPT_HIT WPT_HIT_POS RETURN_HOME_POS -s -q --format=var:val |
  awk -v capture=4 -v slip=10 -v home_slip=8 \
      -v order="60,-40 60,-160 150,-160 180,-100 150,-40 60,-40 60,-160 150,-160 180,-100 150,-40" '
    function dist(ax, ay, bx, by) { return sqrt((ax-bx)^2 + (ay-by)^2) }
    BEGIN { split(order, want, " ") }
    $1 == "WPT_HIT" { split($2, p, ","); px = p[1]; py = p[2]; next }
    $1 == "WPT_HIT_POS" {
      split($2, v, ","); n++; d = dist(px, py, v[1], v[2])
      kind = d <= capture ? "capture" : (d <= slip ? "slip" : "OUTSIDE")
      if (kind == "OUTSIDE") bad++
      if (want[n] != px "," py) { kind = kind ", OUT OF ORDER: expected (" want[n] ")"; bad++ }
      printf "  hit %2d: waypoint (%s,%s), vehicle at (%s,%s), %.1f m (%s)\n", n, px, py, v[1], v[2], d, kind
      next
    }
    $1 == "RETURN_HOME_POS" {
      split($2, v, ","); d = dist(0, 0, v[1], v[2]); home = 1
      if (d > home_slip) bad++
      printf "  home  : vehicle at (%s,%s), %.1f m from (0,0)\n", v[1], v[2], d
    }
    END {
      if (!home) { print "  home  : never arrived"; bad++ }
      printf "HITS=%d BAD=%d\n", n, bad
    }')
echo "$report" | grep -v '^HITS='
hits=$(echo "$report" | sed -n 's/^HITS=\([0-9]*\) BAD=\([0-9]*\)$/\1/p')
bad=$(echo "$report" | sed -n 's/^HITS=\([0-9]*\) BAD=\([0-9]*\)$/\2/p')
printf 'wall time: %.1f s\n' "$(echo "$end - $start" | bc -l 2>/dev/null || echo 0)"
echo "alog: $alog"
if [ "$launch_rc" -eq 0 ] && [ "$grade" = "pass" ] && [ "${hits:-0}" -eq 10 ] && [ "${bad:-1}" -eq 0 ]; then
  echo "PASS: Alpha mission (pMissionEval: $grade, $hits waypoint hits in order, home reached)"
  exit 0
fi
echo "FAIL: Alpha mission (pMissionEval: $grade, $hits waypoint hits, $bad out of radius; run folder $work)"
exit 1
