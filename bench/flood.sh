#!/usr/bin/env bash
# /healthz under a flood of long /control batches (issue 15.4): starts the release service on a
# free port of 127.0.0.1 and, for each connection count, floods it with 1024-entry `optimal`
# batches (wrk, CONNECTIONS connections) while a second wrk asks /healthz over one connection;
# prints /healthz's p50/p99/max, and how the flood was answered (req/s, non-2xx: shed with 503).
# A flood of small /gait bodies at the first count is the reference.
#
#   bench/flood.sh                          # 48 and 256 connections, 15 s each
#   COUNTS="48" DURATION=5 bench/flood.sh
#   BIN=/tmp/old/compass-gait bench/flood.sh   # another build, the same way
#   ARGS="--max-light-batch 1024" bench/flood.sh  # batches as light work (the old behaviour)
#
# Bounded: loopback only, each wrk stops after DURATION seconds, the server is killed at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
DURATION=${DURATION:-15}
COUNTS=${COUNTS:-48 256}
ARGS=${ARGS:-}
command -v wrk >/dev/null || { apt-get update -qq && apt-get install -y -qq wrk >/dev/null; }
if [ -z "${BIN:-}" ]; then
    cargo build --release --locked --quiet --bin compass-gait
fi
BIN=${BIN:-target/release/compass-gait}
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
# shellcheck disable=SC2086
"$BIN" --addr "127.0.0.1:$port" --log warn $ARGS >/dev/null 2>&1 &
server=$!
trap 'kill "$server" 2>/dev/null || true; wait 2>/dev/null || true' EXIT
for _ in $(seq 100); do
    curl -sf "http://127.0.0.1:$port/healthz" >/dev/null && break
    sleep 0.1
done
batch=$(python3 -c 'import json; print(json.dumps({"nominal": {"human_speed_mps": 1.3}, "measured_speeds": [0.2 + 0.5 * i / 1024 for i in range(1024)], "strategy": "optimal"}))')
gait='{"step_length": 0.73, "speed": 0.41}'

ms() { awk '{v=$1; if (v ~ /us$/) {sub(/us/,"",v); printf "%.2f", v/1000} else if (v ~ /ms$/) {sub(/ms/,"",v); printf "%.2f", v} else if (v ~ /s$/) {sub(/s/,"",v); printf "%.0f", v*1000}}'; }

# flood NAME BODY PATH CONNECTIONS
flood() {
    local out health
    out=$(mktemp) health=$(mktemp)
    BODY="$2" wrk -t2 -c"$4" -d"${DURATION}s" -s bench/post.lua "http://127.0.0.1:$port$3" >"$out" 2>&1 &
    local flooder=$!
    sleep 1
    wrk -t1 -c1 -d"$((DURATION - 2))s" --latency "http://127.0.0.1:$port/healthz" >"$health" 2>&1
    wait "$flooder"
    local p50 p99 max rps non2xx
    p50=$(awk '$1 == "50%" {print $2}' "$health" | ms)
    p99=$(awk '$1 == "99%" {print $2}' "$health" | ms)
    max=$(awk '$1 == "Latency" {print $4}' "$health" | ms)
    rps=$(awk '/Requests\/sec/ {print $2}' "$out")
    non2xx=$(awk '/Non-2xx/ {print $5}' "$out")
    printf '%-34s %4s conn: /healthz p50 %7s ms  p99 %7s ms  max %7s ms | flood %8s req/s, non-2xx %s\n' \
        "$1" "$4" "$p50" "$p99" "$max" "$rps" "${non2xx:-0}"
    rm -f "$out" "$health"
}

printf 'flood %ss each, %s CPUs, ARGS=%q, load before %s\n' "$DURATION" "$(nproc)" "$ARGS" \
    "$(cut -d' ' -f1-3 /proc/loadavg)"
first=${COUNTS%% *}
flood "POST /gait (reference)" "$gait" /gait "$first"
for c in $COUNTS; do
    flood "POST /control, 1024-entry optimal" "$batch" /control "$c"
done
printf 'load after %s\n' "$(cut -d' ' -f1-3 /proc/loadavg)"
