#!/usr/bin/env python3
"""The N-step plans of the solver's benches the usual way, as DynLoco's `optwalk` would set them
up (issue 12's peer): `scipy.optimize.minimize` with SLSQP over the intermediate mid-stance
speeds (and, with the step length free, every step's half-angle), each step's push-off from the
closed-form step map of MODEL.md, each half-step time by `scipy.integrate.quad`, the arrival time
(and the distance) as equality constraints and P ≥ 0 and the ground-force margins as
inequalities, started from the nominal gait at every node.

The problems are `cargo bench --bench solver -- horizon`'s: the nominal human gait at 1.3 m/s
(θ₀, w₀, T₀ as the service gives them without units), arrive after N T₀, end at w₀:
- `15_fixed`: 15 steps, a 7.5 cm curb (per ℓ = 1 m) under the eighth, θ = θ₀ on every step;
- `15_free`: the same with both inputs free and the distance the fixed plan covers;
- `100_fixed`: 100 steps, a 7.5 cm curb under every tenth, θ = θ₀.
For each: the cost SLSQP reaches, its constraint residuals and its median time over a few solves;
then the service's answer to the same request, if a server is given (SERVER=host:port).

    bench/peer/.venv/bin/python bench/peer/horizon.py [15_fixed 15_free 100_fixed]
    SERVER=127.0.0.1:8080 bench/peer/.venv/bin/python bench/peer/horizon.py
"""

import json
import math
import os
import statistics
import sys
import time
import urllib.request

import numpy as np
from scipy.integrate import quad
from scipy.optimize import minimize

THETA = 0.3777166925720617
W0 = 0.3742861601411043
T0 = 1.7767928880613886
CURB = 0.075


def half_time(w, phi):
    """T½(w, φ) = ∫₀^φ dx / √(w² + 4 sin²(x/2))."""
    value, _ = quad(lambda x: 1.0 / math.sqrt(w * w + 4.0 * math.sin(x / 2.0) ** 2), 0.0, phi)
    return value


def step(wk, wn, h, theta):
    """(P, T, D, margins) of the step from wk to wn over a rise h at the half-angle theta."""
    delta = math.asin(h / (2.0 * math.sin(theta)))
    vm = math.sqrt(wk * wk + 4.0 * math.sin((theta - delta) / 2.0) ** 2)
    vp = math.sqrt(wn * wn + 4.0 * math.sin((theta + delta) / 2.0) ** 2)
    p = (vp - vm * math.cos(2.0 * theta)) / math.sin(2.0 * theta)
    t = half_time(wk, theta - delta) + half_time(wn, theta + delta)
    d = 2.0 * math.sin(theta) * math.cos(delta)
    margins = (1.0 - wk * wk, math.cos(theta - delta) - vm * vm, math.cos(theta + delta) - vp * vp)
    return p, t, d, margins


class Problem:
    def __init__(self, name, n, every, free):
        self.name, self.n, self.free = name, n, free
        self.terrain = [CURB if k % every == every - 1 else 0.0 for k in range(n)]
        self.arrival = n * T0
        # The distance the fixed plan covers (what the bench gives the free one).
        self.distance = sum(
            2.0 * math.sin(THETA) * math.cos(math.asin(h / (2.0 * math.sin(THETA))))
            for h in self.terrain
        )

    def unpack(self, x):
        n = self.n
        w = [W0, *(float(v) for v in x[: n - 1]), W0]
        thetas = [float(t) for t in x[n - 1 :]] if self.free else [THETA] * n
        return w, thetas

    def steps(self, x):
        w, thetas = self.unpack(x)
        return [step(w[k], w[k + 1], self.terrain[k], thetas[k]) for k in range(self.n)]

    def cost(self, x):
        return sum(0.5 * s[0] ** 2 for s in self.steps(x))

    def equalities(self, x):
        s = self.steps(x)
        out = [sum(t for _, t, _, _ in s) - self.arrival]
        if self.free:
            out.append(sum(d for _, _, d, _ in s) - self.distance)
        return np.array(out)

    def inequalities(self, x):
        out = []
        for p, _, _, margins in self.steps(x):
            out.append(p)
            out.extend(margins)
        return np.array(out)

    def solve(self):
        n = self.n
        x0 = np.full(n - 1, W0)
        bounds = [(1e-6, 1.0)] * (n - 1)
        if self.free:
            x0 = np.concatenate([x0, np.full(n, THETA)])
            bounds += [(0.05, 1.2)] * n
        return minimize(
            self.cost,
            x0,
            method="SLSQP",
            bounds=bounds,
            constraints=[
                {"type": "eq", "fun": self.equalities},
                {"type": "ineq", "fun": self.inequalities},
            ],
            options={"ftol": 1e-12, "maxiter": 500},
        )

    def request(self):
        body = {
            "nominal": {"human_speed_mps": 1.3},
            "measured_speed": W0,
            "horizon": self.n,
            "terrain": self.terrain,
            "arrival_time": self.arrival,
        }
        if self.free:
            body["distance"] = self.distance
        else:
            body["limits"] = {"min_half_angle": THETA, "max_half_angle": THETA}
        return body


PROBLEMS = {
    "15_fixed": Problem("15_fixed", 15, 8, False),
    "15_free": Problem("15_free", 15, 8, True),
    "100_fixed": Problem("100_fixed", 100, 10, False),
}
# Solves timed per problem (SLSQP on 100 steps takes tens of seconds a solve).
SOLVES = {"15_fixed": 5, "15_free": 5, "100_fixed": 1}


def main():
    names = sys.argv[1:] or list(PROBLEMS)
    server = os.environ.get("SERVER")
    for name in names:
        problem = PROBLEMS[name]
        times = []
        result = None
        for _ in range(SOLVES[name]):
            started = time.perf_counter()
            result = problem.solve()
            times.append(time.perf_counter() - started)
        eq = problem.equalities(result.x)
        worst = float(np.min(problem.inequalities(result.x)))
        print(
            f"{name}: SLSQP cost {result.fun:.15g}, equality residuals "
            f"{', '.join(f'{e:.3g}' for e in eq)}, least inequality {worst:.3g}, "
            f"success {result.success} ({result.message}), {result.nit} iterations, "
            f"{result.nfev} cost evaluations; median {statistics.median(times) * 1e3:.1f} ms "
            f"over {len(times)} solves"
        )
        if not server:
            continue
        request = urllib.request.Request(
            f"http://{server}/control/plan",
            data=json.dumps(problem.request()).encode(),
            headers={"content-type": "application/json"},
        )
        with urllib.request.urlopen(request, timeout=60) as response:
            plan = json.load(response)
        residuals = plan["residuals"]
        w, _ = problem.unpack(result.x)
        served = [s["measured_speed"] for s in plan["steps"]]
        print(
            f"{name}: service cost {plan['cost']:.15g}, time residual {residuals['time']:.3g}, "
            f"distance residual {residuals.get('distance', 0.0):.3g}, KKT residual "
            f"{plan['optimality']['kkt_residual']:.3g}; cost difference SLSQP − service "
            f"{result.fun - plan['cost']:.3g}; largest speed difference "
            f"{max(abs(a - b) for a, b in zip(w, served)):.3g}"
        )


if __name__ == "__main__":
    main()
