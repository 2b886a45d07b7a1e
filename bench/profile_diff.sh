#!/usr/bin/env bash
# Where a loaded server's time goes, and what one setting adds: the release service under
# `wrk -t1 -c64` on POST /gait, profiled with `perf record` once at --log A and once at --log B
# (default: warn, info), then each symbol's cost per request (its share of the samples times
# the server's CPU time per request: its samples at 4000 Hz over the requests wrk completed)
# for both, and their difference, largest first. A or B may be `bare`: bare axum (bench/baseline.rs)
# echoing the same body, the framework's floor.
#
#   bench/profile_diff.sh               # warn against info, 5 s each
#   A=bare B=warn bench/profile_diff.sh # what the service at --log warn adds to bare axum
#   A=bare+work B=warn bench/profile_diff.sh   # what the stack adds to the same work
#   A=warn B=info DURATION=8 TOP=60 bench/profile_diff.sh
#   CONNECTIONS=1 A=warn B=info bench/profile_diff.sh   # one connection: a latency's costs
set -euo pipefail
cd "$(dirname "$0")/.."
A=${A:-warn} B=${B:-info} DURATION=${DURATION:-5} TOP=${TOP:-40} CONNECTIONS=${CONNECTIONS:-64}
if [ -z "${BIN:-}" ] || [ -z "${BASE_BIN:-}" ]; then
    cargo build --release --locked --quiet --bin compass-gait --example bare-axum
fi
BIN=${BIN:-target/release/compass-gait}
BASE_BIN=${BASE_BIN:-target/release/examples/bare-axum}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for level in "$A" "$B"; do
    port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
    path=/gait
    if [ "$level" = bare ] || [ "$level" = bare+work ]; then
        taskset -c 0 "$BASE_BIN" "127.0.0.1:$port" >/dev/null 2>&1 &
        [ "$level" = bare ] && path=/echo
    else
        taskset -c 0 "$BIN" --log "$level" --addr "127.0.0.1:$port" >/dev/null 2>&1 &
    fi
    server=$!
    for _ in $(seq 100); do curl -sf "http://127.0.0.1:$port/healthz" >/dev/null && break; sleep 0.1; done
    perf record -q -F 4000 -o "$dir/$level.data" -p "$server" -- sleep "$DURATION" 2>/dev/null &
    recorder=$!
    BODY='{"step_length": 0.73, "speed": 0.41}' taskset -c 1 wrk -t1 -c"$CONNECTIONS" -d"${DURATION}s" \
        -s bench/post.lua "http://127.0.0.1:$port$path" | awk '/requests in/ {print $1}' >"$dir/$level.requests"
    wait "$recorder" || true
    kill "$server"
    wait "$server" 2>/dev/null || true
    perf report -i "$dir/$level.data" --no-children --sort sym --stdio -g none 2>/dev/null \
        | grep -v '^#' | grep '%' >"$dir/$level.txt"
    perf script -i "$dir/$level.data" -F ip 2>/dev/null | wc -l >"$dir/$level.samples"
done
python3 - "$dir" "$A" "$B" "$TOP" "$DURATION" "$CONNECTIONS" <<'PY'
import re
import sys

d, a, b, top, duration, conns = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), float(sys.argv[5]), sys.argv[6]

def load(level):
    requests = int(open(f"{d}/{level}.requests").read())
    cpu_s = int(open(f"{d}/{level}.samples").read()) / 4000
    us = cpu_s * 1e6 / requests  # the server's CPU time (all its threads) per request
    load.rate[level] = requests / duration
    costs = {}
    for line in open(f"{d}/{level}.txt"):
        m = re.match(r"\s*([\d.]+)%\s+\[(.)\]\s+(.*)", line)
        if m:
            name = m.group(3).strip()[:100]
            costs[name] = costs.get(name, 0) + float(m.group(1)) * us / 100
    return us, costs

load.rate = {}
(ua, ca), (ub, cb) = load(a), load(b)
names = {"bare": "bare axum (POST /echo)", "bare+work": "bare axum serving the /gait handler"}
name = lambda level: names.get(level, f"--log {level}")
print(f"POST /gait under wrk -t1 -c{conns}: {load.rate[a]:,.0f} req/s at {name(a)} ({ua:.1f} µs of CPU a request), "
      f"{load.rate[b]:,.0f} at {name(b)} ({ub:.1f} µs)\n")
print(f"| µs a request at {a} | at {b} | difference | symbol |")
print("| ---: | ---: | ---: | --- |")
for k in sorted(set(ca) | set(cb), key=lambda k: -(cb.get(k, 0) - ca.get(k, 0)))[:top]:
    print(f"| {ca.get(k, 0):.2f} | {cb.get(k, 0):.2f} | {cb.get(k, 0) - ca.get(k, 0):+.2f} | `{k}` |")
PY
