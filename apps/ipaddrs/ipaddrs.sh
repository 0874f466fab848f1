#!/bin/sh
# ipaddrs.sh: this machine's IPv4 addresses other than loopback, one a line, as the original
# mission scripts ask for them (launch_shoreside.sh: `ipaddrs.sh --blunt`, then the address
# is used only if the exit status is 0). --blunt prints the first one alone. Exit status 1
# when the machine has none (only loopback): the scripts then keep "localhost".
BLUNT=""
for ARGI; do
    case "$ARGI" in
        --blunt|-b) BLUNT="yes" ;;
        --help|-h)
            echo "Usage: ipaddrs.sh [--blunt]"
            echo "  Prints this machine's IPv4 addresses (not loopback), one a line."
            echo "  --blunt, -b   Only the first address. Exit status 1 if there is none."
            exit 0 ;;
        *) echo "ipaddrs.sh: bad argument: $ARGI" >&2; exit 2 ;;
    esac
done

ADDRS=""
if command -v ip >/dev/null 2>&1; then
    ADDRS=$(ip -4 -o addr show 2>/dev/null | awk '{split($4, a, "/"); print a[1]}')
elif command -v hostname >/dev/null 2>&1; then
    ADDRS=$(hostname -I 2>/dev/null | tr ' ' '\n')
fi
ADDRS=$(printf '%s\n' "$ADDRS" | grep -E '^[0-9]+\.[0-9]+\.[0-9]+\.[0-9]+$' | grep -v '^127\.')

if [ -z "$ADDRS" ]; then
    exit 1
fi
if [ "$BLUNT" = "yes" ]; then
    printf '%s\n' "$ADDRS" | head -n 1
else
    printf '%s\n' "$ADDRS"
fi
exit 0
