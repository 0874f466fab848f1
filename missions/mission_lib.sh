# mission_lib.sh: what the launch scripts of this folder share (sourced, not run).

# A TCP port nothing on this host uses (listening or connected), picked below the ephemeral
# range so no outgoing connection takes it before a MOOSDB binds it. Plain bash and ss: a
# python3 start-up alone costs about 0.5 s, half the launch-to-first-decision budget.
free_port() {
  local lo=32768 p
  read -r lo _ < /proc/sys/net/ipv4/ip_local_port_range 2>/dev/null || lo=32768
  ((lo > 20000)) || lo=60000
  if command -v ss > /dev/null; then
    for _ in $(seq 50); do
      p=$((10000 + RANDOM % (lo - 10000)))
      [ -z "$(ss -Htanu "( sport = :$p )" 2>/dev/null)" ] && { echo "$p"; return; }
    done
  fi
  python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])' 2>/dev/null
}

# n distinct free ports, one per line.
free_ports() {
  local n=$1 p taken=" "
  while ((n > 0)); do
    p=$(free_port) || return 1
    [[ "$taken" == *" $p "* ]] && continue
    taken+="$p "
    echo "$p"
    n=$((n - 1))
  done
}

# The mission's grade from pMissionEval's report file: pass, fail or none.
grade_of() {
  local grade=none
  if [ -f "$1" ]; then
    grade=$(grep -oE 'grade=[a-z]+' "$1" | tail -1 | cut -d= -f2)
    [ -n "$grade" ] || grade=none
  fi
  echo "$grade"
}

# What uMayFinish's exit code says of the run: evaluated, timed_out or error_<code>.
finish_of() {
  case $1 in
    0) echo evaluated ;;
    1) echo timed_out ;;
    *) echo "error_$1" ;;
  esac
}

# The launch scripts' exit status for a grade: 0 pass, 1 fail, 2 otherwise.
exit_for_grade() {
  case $1 in
    pass) exit 0 ;;
    fail) exit 1 ;;
    *) exit 2 ;;
  esac
}
