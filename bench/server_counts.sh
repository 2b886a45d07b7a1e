#!/usr/bin/env bash
# User-space instructions per request of a server at one connection, counted by callgrind:
# bare axum's routes under `axum::serve` against the same routes under compass-gait's own
# accept loop (`bench/baseline.rs`, `--accept-loop`), so that what the loop's own code costs
# (hyper's header-read timer, the connection's future, the write-timeout wrapper) is a count
# that the machine's load does not move. The kernel's share is not counted: for it see
# `bench/cpu_per_request.sh`.
#
#   bench/server_counts.sh                 GET /healthz and POST /gait, N=200
#   N=300 ROUTES="/gait" bench/server_counts.sh
#   BIN=<a bare-axum binary> bench/server_counts.sh
#
# Each figure is (instructions serving 2N requests - instructions serving N) / N, each run
# from the server's start to its graceful stop (ctrl-c), one keep-alive connection, requests
# one after another (a Python client).
set -euo pipefail
shopt -s inherit_errexit
if [ -n "${BIN:-}" ]; then BIN="$(realpath "$BIN")"; fi
cd "$(dirname "$0")/.."
n="${N:-200}"
routes="${ROUTES:-/healthz /gait}"
if [ -z "${BIN:-}" ]; then
    cargo build --release --locked --quiet --example bare-axum
    BIN="$PWD/target/release/examples/bare-axum"
fi
for tool in valgrind python3; do
    if ! command -v "$tool" >/dev/null; then
        echo "$tool is missing (apt-get install valgrind python3)" >&2
        exit 1
    fi
done
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
cat > "$out/client.py" <<'PY'
import http.client, sys, time
port, n, path = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
body = b'{"step_length": 0.73, "speed": 0.41}'
for _ in range(600):  # valgrind starts the server slowly: up to a minute
    try:
        c = http.client.HTTPConnection("127.0.0.1", port, timeout=60)
        c.connect()
        break
    except OSError:
        time.sleep(0.1)
else:
    sys.exit(f"no server on port {port}")
for _ in range(n):
    if path == "/healthz":
        c.request("GET", path)
    else:
        c.request("POST", path, body=body, headers={"content-type": "application/json"})
    r = c.getresponse()
    answer = r.read()
    if r.status != 200:
        sys.exit(f"{path}: {r.status} {answer!r}")
c.close()
PY
free_port() {
    python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}
count() { # requests path [server args] -> instructions of the whole run
    local requests=$1 path=$2 port file pid
    shift 2
    port=$(free_port)
    file="$out/cg.$port"
    valgrind --tool=callgrind --callgrind-out-file="$file" "$BIN" "127.0.0.1:$port" "$@" \
        >/dev/null 2>"$file.err" &
    pid=$!
    if ! python3 "$out/client.py" "$port" "$requests" "$path"; then
        kill "$pid" 2>/dev/null || true
        cat "$file.err" >&2
        exit 1
    fi
    kill -INT "$pid"
    wait "$pid" || true
    awk '/^summary:/ {print $2}' "$file"
}
per_request() {
    local a b
    a=$(count "$n" "$@")
    b=$(count "$((2 * n))" "$@")
    echo $(( (b - a) / n ))
}
printf '| route | axum::serve | the accept loop | difference |\n| --- | ---: | ---: | ---: |\n'
for path in $routes; do
    method=GET
    if [ "$path" != /healthz ]; then method=POST; fi
    s=$(per_request "$path")
    l=$(per_request "$path" --accept-loop)
    printf '| `%s %s` | %s | %s | %+d |\n' "$method" "$path" "$s" "$l" $((l - s))
done
