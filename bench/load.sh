#!/usr/bin/env bash
# Load benchmark: starts the release binary on a free port and measures, in one run, GET /healthz
# and the light POST endpoints at 64 connections with wrk: requests/s, p50, p99, errors, and
# each endpoint's throughput as a ratio to /healthz from the same run.
#
#   bench/load.sh            # 20 s per endpoint, the service's default logging
#   DURATION=5 LOG=warn bench/load.sh
#   BIN=/tmp/old/compass-gait bench/load.sh   # another build, same run
#
# On a machine with at least 2 CPUs the server is pinned to CPU 0 and wrk to CPU 1 (taskset),
# so that the load generator does not steal the server's time; PIN=0 turns that off.
set -euo pipefail
cd "$(dirname "$0")/.."
DURATION=${DURATION:-20}
CONNECTIONS=${CONNECTIONS:-64}
THREADS=${THREADS:-2}
PIN=${PIN:-1}
server_cpu=() client_cpu=()
if [ "$PIN" = 1 ] && [ "$(nproc)" -ge 2 ] && command -v taskset >/dev/null; then
    server_cpu=(taskset -c 0) client_cpu=(taskset -c 1)
    THREADS=${THREADS_PINNED:-1}
fi
LOG=${LOG:-info}

if ! command -v wrk >/dev/null; then
    echo "installing wrk" >&2
    (apt-get update -qq && apt-get install -y -qq wrk) >/dev/null
fi
# BIN=path/to/compass-gait measures another build (say, of an older commit) the same way.
if [ -z "${BIN:-}" ]; then
    cargo build --release --quiet --bin compass-gait
    BIN=target/release/compass-gait
fi
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
"${server_cpu[@]}" "$BIN" --addr "127.0.0.1:$port" --log "$LOG" >/dev/null 2>&1 &
server=$!
trap 'kill $server 2>/dev/null; wait $server 2>/dev/null || true' EXIT
for _ in $(seq 100); do
    curl -sf "http://127.0.0.1:$port/healthz" >/dev/null && break
    sleep 0.1
done

nominal='{"human_speed_mps": 1.3}'
endpoints=(
    "GET /healthz|"
    "POST /gait|{\"step_length\": 0.73, \"speed\": 0.41}"
    "POST /control (switching)|{\"nominal\": $nominal, \"measured_speed\": 0.45}"
    "POST /control (optimal)|{\"nominal\": $nominal, \"measured_speed\": 0.8, \"strategy\": \"optimal\"}"
    "POST /reachability|{\"from_speed\": 0.3, \"to_speed\": 0.5}"
    "POST /capture|{\"speed\": 0.5}"
)

# wrk's latency lines are like "50%  310.00us"; print them in µs.
to_us() { awk '{v=$1; if (v ~ /us$/) {sub(/us/,"",v); print v} else if (v ~ /ms$/) {sub(/ms/,"",v); print v*1000} else if (v ~ /s$/) {sub(/s/,"",v); print v*1e6}}'; }

pinning="not pinned"
[ ${#server_cpu[@]} -gt 0 ] && pinning="server on CPU 0, wrk on CPU 1"
printf 'wrk -t%s -c%s -d%ss, logging %s, %s CPUs, %s\n\n' "$THREADS" "$CONNECTIONS" "$DURATION" "$LOG" "$(nproc)" "$pinning"
printf '%-26s %12s %10s %10s %8s %9s\n' endpoint 'requests/s' 'p50 µs' 'p99 µs' errors 'ratio'
base=""
for entry in "${endpoints[@]}"; do
    name=${entry%%|*}
    body=${entry#*|}
    path=$(echo "$name" | awk '{print $2}')
    if [ -z "$body" ]; then
        out=$("${client_cpu[@]}" wrk -t"$THREADS" -c"$CONNECTIONS" -d"${DURATION}s" --latency "http://127.0.0.1:$port$path")
    else
        out=$(BODY="$body" "${client_cpu[@]}" wrk -t"$THREADS" -c"$CONNECTIONS" -d"${DURATION}s" --latency -s bench/post.lua "http://127.0.0.1:$port$path")
    fi
    rps=$(echo "$out" | awk '/Requests\/sec/ {print $2}')
    p50=$(echo "$out" | awk '$1 == "50%" {print $2}' | to_us)
    p99=$(echo "$out" | awk '$1 == "99%" {print $2}' | to_us)
    non2xx=$(echo "$out" | awk '/Non-2xx/ {print $5}')
    sock=$(echo "$out" | awk '/Socket errors/ {gsub(",", ""); print $4 + $6 + $8 + $10}')
    errors=$(( ${non2xx:-0} + ${sock:-0} ))
    [ -z "$base" ] && base=$rps
    ratio=$(awk -v a="$rps" -v b="$base" 'BEGIN {printf "%.2f", a / b}')
    printf '%-26s %12.0f %10.0f %10.0f %8d %9s\n' "$name" "$rps" "$p50" "$p99" "$errors" "$ratio"
done
