#!/usr/bin/env python3
"""Prints every criterion benchmark's latest estimate (mean, with its 95% interval) from
target/criterion, in the order given on the command line (group prefixes), e.g.
    bench/criterion_summary.py half_step_time steady_gait control http"""
import json
import sys
from pathlib import Path

import os
ROOT = Path(os.environ.get("CRITERION_HOME", Path(__file__).resolve().parents[1] / "target" / "criterion"))


def fmt(ns: float) -> str:
    for unit, scale in (("s", 1e9), ("ms", 1e6), ("µs", 1e3)):
        if ns >= scale:
            return f"{ns / scale:.3g} {unit}"
    return f"{ns:.3g} ns"


def main() -> int:
    rows = []
    for est in sorted(ROOT.glob("**/new/estimates.json")):
        bench = json.loads((est.parent / "benchmark.json").read_text())
        mean = json.loads(est.read_text())["mean"]
        rows.append((bench["full_id"], mean["point_estimate"], mean["confidence_interval"]))
    order = sys.argv[1:] or [""]
    for prefix in order:
        for name, point, ci in rows:
            if name.startswith(prefix):
                print(f"| `{name}` | {fmt(point)} | {fmt(ci['lower_bound'])} – {fmt(ci['upper_bound'])} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
