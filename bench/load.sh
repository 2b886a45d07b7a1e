#!/usr/bin/env bash
# Load benchmark against the framework's floor: starts the release service and a bare axum
# server (bench/baseline.rs, the same lockfile: the same axum, hyper and tokio) on free ports,
# and measures each route on both with wrk, in one run:
#   - requests/s and p99 at 64 connections,
#   - p50 and p99 at 1 connection,
# each with its ratio to the bare server's matching route: `/healthz` to `/healthz`, each JSON
# POST to the bare echo of the same body.
#
#   bench/load.sh                   # 20 s per measurement, the service's default logging
#   DURATION=5 LOG=warn bench/load.sh
#   RUNS=3 bench/load.sh            # three runs; medians, and the ratios' spread (min–max)
#   BIN=/tmp/old/compass-gait bench/load.sh   # another build of the service, same run
#   LOOP=1 bench/load.sh            # also the bare routes under compass-gait's accept loop
#                                   # (connection cap, header-read and write timeouts)
#   BEFORE_BIN=/tmp/old/compass-gait bench/load.sh   # an older build too, in the same run
#   ALSO_LOG=warn bench/load.sh     # the same build a second time at another log level
#   WORK=1 bench/load.sh            # also POST /gait on bare axum serving the service's own
#                                   # /gait handler with none of its layers: the stack's own
#                                   # cost under load, the same work on both sides
#
# Every server runs side by side in each run, route by route, the order rotated between runs,
# so that the machine's drift (10–40 % here) falls on all of them alike.
#
# On a machine with at least 2 CPUs the servers are pinned to CPU 0 and wrk to CPU 1 (taskset),
# so that the load generator does not steal the servers' time; PIN=0 turns that off.
set -euo pipefail
cd "$(dirname "$0")/.."
DURATION=${DURATION:-20}
CONNECTIONS=${CONNECTIONS:-64}
THREADS=${THREADS:-2}
RUNS=${RUNS:-1}
PIN=${PIN:-1}
LOOP=${LOOP:-0}
LOG=${LOG:-info}
server_cpu=() client_cpu=()
if [ "$PIN" = 1 ] && [ "$(nproc)" -ge 2 ] && command -v taskset >/dev/null; then
    server_cpu=(taskset -c 0) client_cpu=(taskset -c 1)
    THREADS=${THREADS_PINNED:-1}
fi

if ! command -v wrk >/dev/null; then
    echo "installing wrk" >&2
    (apt-get update -qq && apt-get install -y -qq wrk) >/dev/null
fi
# BIN=path/to/compass-gait measures another build (say, of an older commit) the same way;
# BASE_BIN another baseline.
if [ -z "${BIN:-}" ] || [ -z "${BASE_BIN:-}" ]; then
    cargo build --release --locked --quiet --bin compass-gait --example bare-axum
fi
BIN=${BIN:-target/release/compass-gait}
BASE_BIN=${BASE_BIN:-target/release/examples/bare-axum}

free_port() {
    python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done; wait 2>/dev/null || true' EXIT
wait_up() {
    for _ in $(seq 100); do
        curl -sf "http://127.0.0.1:$1/healthz" >/dev/null && return 0
        sleep 0.1
    done
    echo "the server on port $1 did not come up" >&2
    exit 1
}
cg_port=$(free_port)
"${server_cpu[@]}" "$BIN" --addr "127.0.0.1:$cg_port" --log "$LOG" >/dev/null 2>&1 &
pids+=($!)
base_port=$(free_port)
"${server_cpu[@]}" "$BASE_BIN" "127.0.0.1:$base_port" >/dev/null 2>&1 &
pids+=($!)
servers=("cg|$cg_port" "bare|$base_port")
if [ "$LOOP" = 1 ]; then
    loop_port=$(free_port)
    "${server_cpu[@]}" "$BASE_BIN" "127.0.0.1:$loop_port" --accept-loop >/dev/null 2>&1 &
    pids+=($!)
    servers+=("loop|$loop_port")
fi
if [ -n "${BEFORE_BIN:-}" ]; then
    before_port=$(free_port)
    "${server_cpu[@]}" "$BEFORE_BIN" --addr "127.0.0.1:$before_port" --log "$LOG" >/dev/null 2>&1 &
    pids+=($!)
    servers+=("before|$before_port")
fi
if [ -n "${ALSO_LOG:-}" ]; then
    also_port=$(free_port)
    "${server_cpu[@]}" "$BIN" --addr "127.0.0.1:$also_port" --log "$ALSO_LOG" >/dev/null 2>&1 &
    pids+=($!)
    servers+=("also|$also_port")
fi
if [ "${WORK:-0}" = 1 ]; then
    # The bare server's /gait route (bench/baseline.rs): measured on POST /gait only.
    servers+=("work|$base_port")
fi
for s in "${servers[@]}"; do wait_up "${s#*|}"; done

nominal='{"human_speed_mps": 1.3}'
# name|compass-gait path|body (empty: GET); the bare server answers GET /healthz and POST /echo.
routes=(
    "GET /healthz|/healthz|"
    "POST /gait|/gait|{\"step_length\": 0.73, \"speed\": 0.41}"
    "POST /control (switching)|/control|{\"nominal\": $nominal, \"measured_speed\": 0.45}"
    "POST /control (optimal)|/control|{\"nominal\": $nominal, \"measured_speed\": 0.8, \"strategy\": \"optimal\"}"
    "POST /reachability|/reachability|{\"from_speed\": 0.3, \"to_speed\": 0.5}"
    "POST /capture|/capture|{\"speed\": 0.5}"
)

# wrk's latency lines are like "50%  310.00us"; print them in µs.
to_us() { awk '{v=$1; if (v ~ /us$/) {sub(/us/,"",v); print v} else if (v ~ /ms$/) {sub(/ms/,"",v); print v*1000} else if (v ~ /s$/) {sub(/s/,"",v); print v*1e6}}'; }

# measure PORT PATH BODY CONNECTIONS THREADS: "req/s p50 p99 errors"
measure() {
    local url="http://127.0.0.1:$1$2" out
    if [ -z "$3" ]; then
        out=$("${client_cpu[@]}" wrk -t"$5" -c"$4" -d"${DURATION}s" --latency "$url")
    else
        out=$(BODY="$3" "${client_cpu[@]}" wrk -t"$5" -c"$4" -d"${DURATION}s" --latency -s bench/post.lua "$url")
    fi
    local rps p50 p99 non2xx sock
    rps=$(echo "$out" | awk '/Requests\/sec/ {print $2}')
    p50=$(echo "$out" | awk '$1 == "50%" {print $2}' | to_us)
    p99=$(echo "$out" | awk '$1 == "99%" {print $2}' | to_us)
    non2xx=$(echo "$out" | awk '/Non-2xx/ {print $5}')
    sock=$(echo "$out" | awk '/Socket errors/ {gsub(",", ""); print $4 + $6 + $8 + $10}')
    echo "$rps $p50 $p99 $(( ${non2xx:-0} + ${sock:-0} ))"
}

pinning="not pinned"
[ ${#server_cpu[@]} -gt 0 ] && pinning="servers on CPU 0, wrk on CPU 1"
printf 'wrk -t%s -c%s and -t1 -c1, -d%ss each, %s run(s), logging %s, %s CPUs, %s, load %s\n' \
    "$THREADS" "$CONNECTIONS" "$DURATION" "$RUNS" "$LOG" "$(nproc)" "$pinning" \
    "$(cut -d' ' -f1-3 /proc/loadavg)" >&2
raw=$(mktemp)
for run in $(seq "$RUNS"); do
    for entry in "${routes[@]}"; do
        IFS='|' read -r name path body <<<"$entry"
        # Rotate which server goes first, so that a drift of the machine's speed during a
        # run does not always favour the same one.
        k=$(((run - 1) % ${#servers[@]}))
        order=("${servers[@]:k}" "${servers[@]:0:k}")
        for s in "${order[@]}"; do
            who=${s%%|*} port=${s#*|}
            target=$path
            case $who in
                bare | loop) [ -n "$body" ] && target=/echo ;;
                work) [ "$path" = /gait ] || continue ;;
            esac
            read -r rps _ p99 errs <<<"$(measure "$port" "$target" "$body" "$CONNECTIONS" "$THREADS")"
            read -r _ p50_1 p99_1 errs_1 <<<"$(measure "$port" "$target" "$body" 1 1)"
            printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$run" "$name" "$who" "$rps" "$p99" \
                "$p50_1" "$p99_1" $((errs + errs_1)) >>"$raw"
            printf '  run %s %-26s %-5s %9.0f req/s  p99 %7.0f µs  | 1 conn: p50 %5.0f µs p99 %6.0f µs\n' \
                "$run" "$name" "$who" "$rps" "$p99" "$p50_1" "$p99_1" >&2
        done
    done
done

python3 - "$raw" "${ALSO_LOG:-}" <<'PY'
import statistics as st
import sys
from collections import defaultdict

rows = defaultdict(lambda: defaultdict(list))  # (route) -> (server) -> [run values]
order = []
for line in open(sys.argv[1]):
    run, route, who, rps, p99, p50_1, p99_1, errs = line.rstrip("\n").split("\t")
    if route not in order:
        order.append(route)
    rows[route][who].append((int(run), float(rps), float(p99), float(p50_1), float(p99_1), int(errs)))
runs = max(len(v) for r in rows.values() for v in r.values())

def cell(values, digits=0):
    m = st.median(values)
    return f"{m:,.{digits}f}"

def ratio(a, b, key):
    """The median of the per-run ratios a/b, with their min–max when there are several runs."""
    rs = [x[key] / y[key] for x, y in zip(sorted(a), sorted(b)) if y[key] > 0]
    if not rs:
        return "–"
    text = f"{st.median(rs):.2f}"
    if len(rs) > 1:
        text += f" ({min(rs):.2f}–{max(rs):.2f})"
    return text

def table(ours, title, base="bare"):
    print(f"\n{title} ({runs} run{'s' if runs > 1 else ''}; medians, ratios as median (min–max) of the per-run ratios)\n")
    print(f"| route | req/s, 64 conn | {base} | ratio | p99 µs, 64 conn | {base} | ratio "
          f"| p50 µs, 1 conn | {base} | ratio | p99 µs, 1 conn | {base} | ratio | errors |")
    print("| --- |" + " ---: |" * 13)
    for route in order:
        a, b = rows[route].get(ours), rows[route].get(base)
        if not a or not b:
            continue
        col = lambda xs, i: cell([x[i] for x in xs])
        print(f"| {route} | {col(a,1)} | {col(b,1)} | {ratio(a,b,1)} "
              f"| {col(a,2)} | {col(b,2)} | {ratio(a,b,2)} "
              f"| {col(a,3)} | {col(b,3)} | {ratio(a,b,3)} "
              f"| {col(a,4)} | {col(b,4)} | {ratio(a,b,4)} | {sum(x[5] for x in a)} |")

table("cg", "compass-gait against bare axum (each POST against the bare echo of the same body)")
if any("loop" in r for r in rows.values()):
    table("loop", "bare axum's routes under compass-gait's accept loop, against axum::serve")
if any("before" in r for r in rows.values()):
    table("before", "the BEFORE_BIN build against bare axum")
    table("cg", "this build against the BEFORE_BIN build (the same routes)", base="before")
if any("work" in r for r in rows.values()):
    table("cg", "compass-gait's POST /gait against bare axum serving the same handler without the stack", base="work")
if any("also" in r for r in rows.values()):
    table("also", f"this build at --log {sys.argv[2]} against bare axum")
    table("also", f"this build at --log {sys.argv[2]} against itself at the run's log level", base="cg")
PY
rm -f "$raw"
