#!/usr/bin/env python3
"""Prints each terrain benchmark of `benches/solver.rs` beside its level twin, with criterion's
median of each and their ratio, from a criterion directory (default target/criterion, or the
one named by $CRITERION_HOME), e.g. after
    cargo bench --bench solver -- --warm-up-time 1 --measurement-time 3 \\
        '^(take_step|required_push_off|control/|reachability|capture|plan/recovery|steady_gait)'
"""
import json
import os
import sys
from pathlib import Path

ROOT = Path(os.environ.get("CRITERION_HOME", Path(__file__).resolve().parents[1] / "target" / "criterion"))

# (terrain bench, its level twin: the same inputs on level ground)
TWINS = [
    ("take_step/step_up", "take_step"),
    ("required_push_off/step_up", "required_push_off"),
    # the same entry point as the step up's (a Result, the half-angle checked), on level ground
    ("required_push_off/step_up", "required_push_off_on/level"),
]
TWINS += {
    "capture/step_up": "capture",
    "reachability/step_up": "reachability",
    "reachability/slope": "reachability",
    "plan/recovery_from_0.9/three_steps_up": "plan/recovery_from_0.9",
    **{
        f"control/{c}/step_up": f"control/{c}"
        for c in [
            "push_off",
            "step_length",
            "switching_below",
            "switching_above",
            "optimal_nearest_nominal",
            "optimal_least_work",
        ]
    },
    **{
        f"steady_gait_on_slope/{r}": f"steady_gait/{r}"
        for r in [
            "half_angle+midstance_speed",
            "half_angle+push_off",
            "step_length+speed",
            "midstance_speed+push_off",
            "midstance_speed+speed",
            "push_off+speed",
        ]
    },
}.items()


def medians(root: Path) -> dict:
    out = {}
    for est in root.glob("**/new/estimates.json"):
        bench = json.loads((est.parent / "benchmark.json").read_text())
        out[bench["full_id"]] = json.loads(est.read_text())["median"]["point_estimate"]
    return out


def fmt(ns: float) -> str:
    return f"{ns / 1e3:.3g} µs" if ns >= 1e3 else f"{ns:.3g} ns"


def main() -> int:
    root = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT
    m = medians(root)
    print("| terrain bench | level twin | level | terrain | ratio |")
    print("| --- | --- | ---: | ---: | ---: |")
    for terrain, level in TWINS:
        if terrain in m and level in m:
            print(
                f"| `{terrain}` | `{level}` | {fmt(m[level])} | {fmt(m[terrain])} | {m[terrain] / m[level]:.2f} |"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
