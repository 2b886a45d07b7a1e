#!/usr/bin/env python3
"""Times the Rust solver against the paper's way (SciPy quad + brentq, bench/peer/paper_way.py)
on the same inputs in one run, checks they agree to 1e-9, and prints the ratio per computation.

Usage: bench/peer/run.sh (it makes the venv and builds the Rust side), or with SciPy installed:
    cargo build --release --example peer && python3 bench/peer/compare.py
"""
import json
import math
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import paper_way  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
BUDGET_S = 0.3
AGREE = 1e-9

# The §5.1 human gait (g = 10, ℓ = 1, v = 1.3 m/s): V₀ = 1.3/√10, D₀ = 1.25 V₀^0.6.
V0 = 1.3 / math.sqrt(10.0)
D0 = 1.25 * V0**0.6
NOMINAL = paper_way.steady_from_length_speed(D0, V0)
TH0, W0, P0 = NOMINAL["half_angle"], NOMINAL["midstance_speed"], NOMINAL["push_off"]

CASES = (
    [{"kind": "steady_from_length_speed", "d": d, "v": v} for d, v in [(D0, V0), (0.5, 0.3), (0.9, 0.55)]]
    + [{"kind": "push_off_control", "th0": TH0, "p0": P0, "wi": wi, "wt": W0} for wi in (0.1, 0.3, 0.5)]
    + [{"kind": "step_length_control", "th0": TH0, "p0": P0, "wi": wi, "wt": W0} for wi in (0.4, 0.55, 0.7)]
    + [{"kind": "capture", "wi": wi} for wi in (0.2, 0.5, 0.75)]
)


def python_call(case):
    k = case["kind"]
    if k == "steady_from_length_speed":
        return lambda: paper_way.steady_from_length_speed(case["d"], case["v"])
    if k == "push_off_control":
        return lambda: paper_way.push_off_control(case["th0"], case["wi"], case["wt"])
    if k == "step_length_control":
        return lambda: paper_way.step_length_control(case["th0"], case["p0"], case["wi"], case["wt"])
    return lambda: paper_way.capture(case["wi"])


def time_python(f):
    n, start = 0, time.perf_counter()
    while True:
        value = f()
        n += 1
        elapsed = time.perf_counter() - start
        if n >= 3 and elapsed >= BUDGET_S:
            return value, elapsed * 1e9 / n


def main() -> int:
    exe = ROOT / "target" / "release" / "examples" / "peer"
    if not exe.exists():
        subprocess.run(["cargo", "build", "--release", "--example", "peer"], cwd=ROOT, check=True)
    rust = json.loads(
        subprocess.run([str(exe)], input=json.dumps({"budget_s": BUDGET_S, "cases": CASES}),
                       capture_output=True, text=True, check=True).stdout
    )
    print(f"{'computation':<28}{'input':<22}{'python µs':>11}{'rust ns':>10}{'ratio':>9}  agree")
    worst_ratio, worst_diff, by_kind = math.inf, 0.0, {}
    for case, r in zip(CASES, rust):
        expected, py_ns = time_python(python_call(case))
        got = r["result"]
        diff = max(abs(got[k] - v) / max(abs(v), 1e-300) for k, v in expected.items())
        worst_diff = max(worst_diff, diff)
        ratio = py_ns / r["ns_per_call"]
        worst_ratio = min(worst_ratio, ratio)
        by_kind.setdefault(case["kind"], []).append(ratio)
        label = ", ".join(f"{k}={case[k]:.4g}" for k in ("d", "v", "wi") if k in case)
        print(f"{case['kind']:<28}{label:<22}{py_ns / 1e3:>11.1f}{r['ns_per_call']:>10.0f}{ratio:>9.0f}  {diff:.1e}")
    print()
    for kind, ratios in by_kind.items():
        print(f"{kind:<28} speed-up {min(ratios):>7.0f}× to {max(ratios):>7.0f}×")
    print(f"\nslowest speed-up {worst_ratio:.0f}×; largest relative difference {worst_diff:.1e} (must be ≤ {AGREE:g})")
    return 0 if worst_diff <= AGREE else 1


if __name__ == "__main__":
    sys.exit(main())
