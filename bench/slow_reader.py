#!/usr/bin/env python3
"""A steady slow reader of a large answer (issue 15.5): is it served, or cut off while reading?

Starts the service (BIN, default target/release/compass-gait; ARGS added to its flags) on a free
port of 127.0.0.1, asks for the 43.6 MB basin grid CSV and reads it at RATE bytes/s (100,000) in
reads of 10 KB, for at most DURATION seconds (40). Prints how many bytes it read, whether and
when the server cut it off, the write timeout and the load average. Before the fix a 100 KB/s
reader was dropped after 11.7 s with the default 10 s write timeout.

    bench/slow_reader.py
    RATE=20000 DURATION=60 bench/slow_reader.py
    ARGS="--write-timeout-ms 2000" bench/slow_reader.py

Bounded: loopback only, DURATION seconds at most, the server is killed at the end.
"""

import os
import socket
import subprocess
import sys
import time
import urllib.request

BIN = os.environ.get("BIN", "target/release/compass-gait")
RATE = float(os.environ.get("RATE", "100000"))
DURATION = float(os.environ.get("DURATION", "40"))
EXTRA = os.environ.get("ARGS", "").split()
PATH = "/figures/basin?grid=true&resolution=1000"


def main() -> None:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    server = subprocess.Popen(
        [BIN, "--addr", f"127.0.0.1:{port}", "--log", "warn"] + EXTRA,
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
        s = socket.socket()
        s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 65536)
        s.connect(("127.0.0.1", port))
        s.sendall(f"GET {PATH} HTTP/1.1\r\nHost: x\r\nAccept: text/csv\r\n\r\n".encode())
        started = time.monotonic()
        got, cut = 0, None
        chunk = 10_000
        while time.monotonic() - started < DURATION:
            s.settimeout(30)
            try:
                data = s.recv(chunk)
            except OSError:
                data = b""
            if not data:
                cut = time.monotonic() - started
                break
            got += len(data)
            # Steady: never ahead of RATE.
            ahead = got / RATE - (time.monotonic() - started)
            if ahead > 0:
                time.sleep(ahead)
        s.close()
        elapsed = time.monotonic() - started
        load = os.getloadavg()
        verdict = f"cut off after {cut:.1f}s" if cut is not None else "still being served"
        print(
            f"rate={RATE / 1000:g}KB/s read={got / 1e6:.2f}MB in {elapsed:.1f}s: {verdict} "
            f"(args: {' '.join(EXTRA) or 'defaults'}) load={load[0]:.2f},{load[1]:.2f},{load[2]:.2f}"
        )
    finally:
        server.kill()
        server.wait()


if __name__ == "__main__":
    if len(sys.argv) > 1:
        raise SystemExit(__doc__)
    main()
