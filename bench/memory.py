#!/usr/bin/env python3
"""The resident set of the service under clients that ask for large answers and never read them
(issue 15.1), and after they stop.

Starts the service (BIN, default target/release/compass-gait) on a free port of 127.0.0.1, then
for SECONDS runs CLIENTS clients, each of which over and over connects with a small receive
buffer, asks for PATH and waits for the status line: a 503 (shed) it closes, waits the
Retry-After (1 s) and asks again; an answer it leaves unread, its connection open (until the
server's write timeout drops it), and asks again at once on a new connection. Samples the
server's VmRSS every 20 ms, and after the clients stop, waits IDLE seconds and samples again.
Prints one line of figures (MiB) and the load average.

    bench/memory.py                                   # 3 clients of the 43.6 MB basin grid CSV
    CLIENTS=10 bench/memory.py
    PATHS=table bench/memory.py                       # 10,000-row CSV tables
    PATHS=table,basin,table,basin bench/memory.py     # bursts one after the other, one server
    BIN=/tmp/old/compass-gait bench/memory.py         # another build, the same way

Bounded: loopback only, the clients stop after SECONDS, the server is killed at the end.
"""

import json
import os
import socket
import subprocess
import sys
import threading
import time
import urllib.request

BIN = os.environ.get("BIN", "target/release/compass-gait")
CLIENTS = int(os.environ.get("CLIENTS", "3"))
SECONDS = float(os.environ.get("SECONDS_", os.environ.get("DURATION", "15")))
IDLE = float(os.environ.get("IDLE", "3"))
WRITE_TIMEOUT_MS = os.environ.get("WRITE_TIMEOUT_MS", "10000")
WHAT = os.environ.get("PATHS", "basin")
EXTRA = os.environ.get("ARGS", "").split()

TABLE = json.dumps(
    {
        "nominal": {"human_speed_mps": 1.3},
        "from_speed": 0.05,
        "to_speed": 0.95,
        "count": 10000,
        "units": {"leg_length_m": 1.0, "gravity_mps2": 9.81},
    }
).encode()


def request(what: str) -> bytes:
    if what == "basin":
        return (
            b"GET /figures/basin?grid=true&resolution=1000 HTTP/1.1\r\nHost: x\r\n"
            b"Accept: text/csv\r\n\r\n"
        )
    if what == "table":
        return (
            b"POST /control/table HTTP/1.1\r\nHost: x\r\nAccept: text/csv\r\n"
            b"Content-Type: application/json\r\nContent-Length: "
            + str(len(TABLE)).encode()
            + b"\r\n\r\n"
            + TABLE
        )
    raise SystemExit(f"PATHS is basin or table, not {what}")


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def rss_kib(pid: int) -> int:
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


def burst(pid: int, port: int, what: str, start_rss: int) -> None:
    """One burst of CLIENTS hostile clients of `what` for SECONDS, then IDLE seconds of rest."""
    stop = time.monotonic() + SECONDS
    counts = {"asked": 0, "shed": 0}
    lock = threading.Lock()

    def client() -> None:
        req = request(what)
        held = []  # connections whose answers we never read, kept open
        try:
            while time.monotonic() < stop:
                s = socket.socket()
                s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)
                s.settimeout(max(0.1, stop - time.monotonic()))
                try:
                    s.connect(("127.0.0.1", port))
                    s.sendall(req)
                    with lock:
                        counts["asked"] += 1
                    # Wait for the status line only (peeked, not read).
                    head = s.recv(12, socket.MSG_PEEK)
                except OSError:
                    s.close()
                    continue
                if head.startswith(b"HTTP/1.1 503"):
                    with lock:
                        counts["shed"] += 1
                    s.close()
                    time.sleep(1)  # Retry-After
                    continue
                # An answer is coming: leave it unread, and ask again at once.
                held.append(s)
                if len(held) > 64:
                    held.pop(0).close()
        finally:
            for s in held:
                s.close()

    threads = [threading.Thread(target=client, daemon=True) for _ in range(CLIENTS)]
    for t in threads:
        t.start()
    peak = 0
    while time.monotonic() < stop:
        peak = max(peak, rss_kib(pid))
        time.sleep(0.02)
    for t in threads:
        t.join(timeout=5)
    time.sleep(IDLE)
    after = rss_kib(pid)
    load = os.getloadavg()
    mib = lambda k: k / 1024
    print(
        f"{what} clients={CLIENTS} seconds={SECONDS:g} write_timeout_ms={WRITE_TIMEOUT_MS} "
        f"rss_start={mib(start_rss):.1f}MiB peak={mib(peak):.1f}MiB "
        f"after_{IDLE:g}s_idle={mib(after):.1f}MiB asked={counts['asked']} "
        f"shed={counts['shed']} answered={counts['asked'] - counts['shed']} load={load[0]:.2f},{load[1]:.2f},{load[2]:.2f}"
    )


def main() -> None:
    port = free_port()
    server = subprocess.Popen(
        [BIN, "--addr", f"127.0.0.1:{port}", "--log", "warn", "--write-timeout-ms", WRITE_TIMEOUT_MS]
        + EXTRA,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        for _ in range(100):
            try:
                urllib.request.urlopen(f"http://127.0.0.1:{port}/healthz", timeout=1).read()
                break
            except OSError:
                time.sleep(0.1)
        else:
            raise SystemExit("the server did not come up")
        start_rss = rss_kib(server.pid)
        for what in WHAT.split(","):
            burst(server.pid, port, what, start_rss)
    finally:
        server.kill()
        server.wait()


if __name__ == "__main__":
    if len(sys.argv) > 1:
        raise SystemExit(__doc__)
    main()
