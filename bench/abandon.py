#!/usr/bin/env python3
"""CPU-seconds the service spends on work its clients abandoned (issue 15.3).

Starts the service (BIN, default target/release/compass-gait; ARGS added to its flags) on a free
port of 127.0.0.1; CLIENTS (2) clients each send the costliest simulation (10,000 steps,
`recovery: plan`, 5,000 target changes a push-off of at most 0.1 cannot make in one step: every
other step re-planned, about 12 CPU-seconds) and hang up after HANG_UP seconds (0.3). Then samples the
server's CPU time (utime + stime) every 50 ms for at most WATCH seconds (20), stopping early once
it has not grown for a second, and asks a cheap heavy request (a capture figure) every 100 ms to
see when the heavy slots are free again. Prints one line: CPU-seconds spent after the hang-ups,
when the CPU went quiet, when a heavy request was first served, the load average.

    bench/abandon.py
    BIN=/tmp/old/compass-gait bench/abandon.py        # another build, the same way
    HANG_UP=100 bench/abandon.py                      # wait for the answers instead: the cost

Bounded: loopback only, WATCH seconds at most, the server is killed at the end.
"""

import json
import os
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request

BIN = os.environ.get("BIN", "target/release/compass-gait")
CLIENTS = int(os.environ.get("CLIENTS", "2"))
HANG_UP = float(os.environ.get("HANG_UP", "0.3"))
WATCH = float(os.environ.get("WATCH", "20"))
EXTRA = os.environ.get("ARGS", "").split()
TICK = os.sysconf("SC_CLK_TCK")

STEPS = 10_000
WORST = json.dumps(
    {
        "nominal": {"human_speed_mps": 1.3},
        "initial_speed": 0.37428616014110433,
        "step_count": STEPS,
        "strategy": "optimal",
        "recovery": "plan",
        "limits": {"max_push_off": 0.1},
        "target_changes": [
            {"step": k, "target_speed": 0.12 if (k // 2) % 2 else 0.75} for k in range(0, STEPS, 2)
        ],
    }
).encode()


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def cpu_s(pid: int) -> float:
    with open(f"/proc/{pid}/stat") as f:
        fields = f.read().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / TICK


def status(url: str) -> int:
    try:
        return urllib.request.urlopen(url, timeout=5).status
    except urllib.error.HTTPError as e:
        return e.code
    except OSError:
        return 0


def main() -> None:
    port = free_port()
    server = subprocess.Popen(
        [BIN, "--addr", f"127.0.0.1:{port}", "--log", "warn"] + EXTRA,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        for _ in range(100):
            if status(f"http://127.0.0.1:{port}/healthz") == 200:
                break
            time.sleep(0.1)
        else:
            raise SystemExit("the server did not come up")
        head = (
            b"POST /simulate HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
            b"Content-Length: " + str(len(WORST)).encode() + b"\r\n\r\n"
        )
        clients = []
        for _ in range(CLIENTS):
            s = socket.create_connection(("127.0.0.1", port))
            s.sendall(head + WORST)
            clients.append(s)
        sent = time.monotonic()
        time.sleep(HANG_UP)
        for s in clients:
            s.close()
        hung_up = time.monotonic()
        base = cpu_s(server.pid)
        last, last_change, served = base, hung_up, None
        while time.monotonic() - hung_up < WATCH:
            time.sleep(0.05)
            now = cpu_s(server.pid)
            if now > last:
                last, last_change = now, time.monotonic()
            elif time.monotonic() - last_change > 1.0 and served is not None:
                break
            if served is None and status(f"http://127.0.0.1:{port}/figures/capture?resolution=5") == 200:
                served = time.monotonic() - hung_up
        load = os.getloadavg()
        print(
            f"clients={CLIENTS} hang_up={HANG_UP:g}s cpu_after_hang_up={last - base:.2f}s "
            f"cpu_quiet_after={last_change - hung_up:.2f}s "
            f"heavy_served_after={'never' if served is None else f'{served:.2f}s'} "
            f"(cpu before the hang-up {base:.2f}s since start, {hung_up - sent:.2f}s of work) "
            f"load={load[0]:.2f},{load[1]:.2f},{load[2]:.2f}"
        )
    finally:
        server.kill()
        server.wait()


if __name__ == "__main__":
    if len(sys.argv) > 1:
        raise SystemExit(__doc__)
    main()
