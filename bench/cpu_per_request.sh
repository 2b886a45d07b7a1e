#!/usr/bin/env bash
# What a request costs the server under load, in CPU time and system calls: bare axum
# (bench/baseline.rs: its echo, and the service's own /gait handler with none of the layers:
# "bare+work"), the service at --log warn and at --log info, side by side, each under
# `wrk -t1 -c64` for DURATION seconds while `perf stat` counts the server process (all its
# threads: the log writer's and the metrics upkeep's time is in the total).
#
#   bench/cpu_per_request.sh                  # GET /healthz and POST /gait (bare: /echo and /gait), 2 rounds
#   ROUNDS=3 DURATION=8 bench/cpu_per_request.sh
#   BIN=/tmp/old/compass-gait bench/cpu_per_request.sh
#   CONNECTIONS=1 bench/cpu_per_request.sh    # one connection: what a lone caller's request costs
#   BEFORE_BIN=/tmp/old/compass-gait bench/cpu_per_request.sh   # an older build too, at --log
#                                             # info (before), in the same rounds
#   LOOP=1 bench/cpu_per_request.sh           # also bare axum's routes under compass-gait's own
#                                             # accept loop ("bare+loop": connection cap, header-read
#                                             # and write timeouts, TCP_NODELAY), between bare and warn
#
# Servers on CPU 0, wrk on CPU 1 (as bench/load.sh). Needs `perf` (Debian: linux-perf) and
# access to the syscalls tracepoints (root, or kernel.perf_event_paranoid ≤ 1).
set -euo pipefail
cd "$(dirname "$0")/.."
DURATION=${DURATION:-5}
CONNECTIONS=${CONNECTIONS:-64}
ROUNDS=${ROUNDS:-2}
if [ -z "${BIN:-}" ] || [ -z "${BASE_BIN:-}" ]; then
    cargo build --release --locked --quiet --bin compass-gait --example bare-axum
fi
BIN=${BIN:-target/release/compass-gait}
BASE_BIN=${BASE_BIN:-target/release/examples/bare-axum}
command -v perf >/dev/null || { echo "needs perf" >&2; exit 1; }
command -v wrk >/dev/null || { echo "needs wrk (bench/load.sh installs it)" >&2; exit 1; }

free_port() {
    python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true' EXIT
declare -A port pid
start() { # name command... (the address last, or in place of an argument `@ADDR`)
    local name=$1 p a args=()
    shift
    p=$(free_port)
    for a in "$@"; do
        [ "$a" = @ADDR ] && a="127.0.0.1:$p"
        args+=("$a")
    done
    [[ " $* " == *" @ADDR "* ]] || args+=("127.0.0.1:$p")
    taskset -c 0 "${args[@]}" >/dev/null 2>&1 &
    pids+=($!)
    port[$name]=$p pid[$name]=$!
}
LOOP=${LOOP:-0}
start bare "$BASE_BIN"
names=(bare)
if [ "$LOOP" = 1 ]; then
    start bare+loop "$BASE_BIN" @ADDR --accept-loop
    names+=(bare+loop)
fi
start warn "$BIN" --log warn --addr
start info "$BIN" --log info --addr
names+=(warn info)
if [ -n "${BEFORE_BIN:-}" ]; then
    start before "$BEFORE_BIN" --log info --addr
    names+=(before)
fi
for name in "${names[@]}"; do
    for _ in $(seq 100); do
        curl -sf "http://127.0.0.1:${port[$name]}/healthz" >/dev/null && break
        sleep 0.1
    done
done

events=task-clock,context-switches,syscalls:sys_enter_recvfrom,syscalls:sys_enter_writev,syscalls:sys_enter_write,syscalls:sys_enter_epoll_wait,syscalls:sys_enter_futex
printf 'wrk -t1 -c%s -d%ss, servers on CPU 0, wrk on CPU 1, load %s\n\n' "$CONNECTIONS" "$DURATION" "$(cut -d' ' -f1-3 /proc/loadavg)"
printf '| round | route | server | req/s | CPU µs / request | recvfrom | writev | write | epoll_wait | futex | context switches |\n'
printf '| ---: | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n'
for round in $(seq "$ROUNDS"); do
    for route in "GET /healthz" "POST /gait"; do
        rows=(bare bare+work warn info)
        # Its POST is the service's /gait handler, as bare+work's, under the service's loop.
        [ "$LOOP" = 1 ] && rows=(bare bare+work bare+loop warn info)
        [ -n "${BEFORE_BIN:-}" ] && rows+=(before)
        for name in "${rows[@]}"; do
            server=$name path=/healthz lua=()
            if [ "$name" = bare+work ]; then
                [ "$route" = "POST /gait" ] || continue
                server=bare
            fi
            if [ "$route" = "POST /gait" ]; then
                path=/gait lua=(-s bench/post.lua)
                [ "$name" = bare ] && path=/echo
            fi
            stat=$(mktemp)
            perf stat -x, -e "$events" -p "${pid[$server]}" -o "$stat" -- sleep "$DURATION" &
            perf_pid=$!
            out=$(BODY='{"step_length": 0.73, "speed": 0.41}' taskset -c 1 \
                wrk -t1 -c"$CONNECTIONS" -d"${DURATION}s" "${lua[@]}" "http://127.0.0.1:${port[$server]}$path")
            wait "$perf_pid"
            requests=$(echo "$out" | awk '/requests in/ {print $1}')
            python3 - "$stat" "$requests" "$DURATION" "$round" "$route" "$name" <<'PY'
import sys

stat, requests, duration, round_, route, name = sys.argv[1:]
requests, duration = int(requests), float(duration)
counts = {}
for line in open(stat):
    parts = line.strip().split(",")
    if len(parts) > 2 and parts[0] and not parts[0].startswith("#"):
        try:
            counts[parts[2].replace("syscalls:sys_enter_", "")] = float(parts[0])
        except ValueError:
            pass
per = lambda k: f"{counts.get(k, 0) / requests:.2f}"
cpu = counts.get("task-clock", 0) * 1e3 / requests  # task-clock is in ms
print(f"| {round_} | {route} | {name} | {requests / duration:,.0f} | {cpu:.1f} | {per('recvfrom')} | "
      f"{per('writev')} | {per('write')} | {per('epoll_wait')} | {per('futex')} | {per('context-switches')} |")
PY
            rm -f "$stat"
        done
    done
done
