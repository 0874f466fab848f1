#!/usr/bin/env bash
# The short foundation demo: build, start a MOOSDB on a free port, poke two variables with
# uPokeDB and show them arriving in uXMS (one report, non-interactive), then stop the DB.
set -euo pipefail
cd "$(dirname "$0")/.."
setup_log=$(mktemp)
if ! scripts/setup.sh >"$setup_log" 2>&1; then
  tail -40 "$setup_log"; echo "demo: set-up failed (full log: $setup_log)"; exit 1
fi
rm -f "$setup_log"
bin=build/bin
work=$(mktemp -d)
trap 'kill "$db_pid" 2>/dev/null || true; wait "$db_pid" 2>/dev/null || true; rm -rf "$work"' EXIT

"$bin/MOOSDB" --moos_port=0 --moos_community=demo >"$work/db.log" 2>&1 &
db_pid=$!
for _ in $(seq 100); do
  port=$(grep -oE 'port [0-9]+' "$work/db.log" | head -1 | awk '{print $2}' || true)
  [ -n "$port" ] && break
  sleep 0.05
done
[ -n "${port:-}" ] || { echo "demo: the MOOSDB did not start:"; cat "$work/db.log"; exit 1; }
echo "MOOSDB of community 'demo' listening on port $port"
echo
"$bin/uPokeDB" --host=localhost --port="$port" DEPLOY=true SPEED=1.5 "GREETING=hello, moos"
echo
"$bin/uXMS" --serverhost=localhost --serverport="$port" --show=source --reports=1 \
  DEPLOY SPEED GREETING
