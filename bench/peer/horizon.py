#!/usr/bin/env python3
"""The N-step plan the usual way, as DynLoco's `optwalk` would set it up (issue 12's peer):
`scipy.optimize.minimize` with SLSQP over the intermediate mid-stance speeds, each step's push-off
from the closed-form step map of MODEL.md, each half-step time by `scipy.integrate.quad`, the
arrival time as an equality constraint and the ground-force margins as inequalities. Step length
fixed (θ = θ₀ on every step), as `optwalk` does.

The problem is the README's: the nominal human gait at 1.3 m/s (θ₀, w₀, T₀ as the service gives
them without units), 15 steps, a 7.5 cm curb (per ℓ = 1 m) under the eighth, arrive after 15 T₀,
end at w₀. Prints the cost SLSQP reaches, its constraint residuals, and its median time over a
few solves; then the service's answer to the same request, if a server is given (SERVER=host:port).

    bench/peer/.venv/bin/python bench/peer/horizon.py
    SERVER=127.0.0.1:8080 bench/peer/.venv/bin/python bench/peer/horizon.py
"""

import json
import math
import os
import statistics
import time
import urllib.request

import numpy as np
from scipy.integrate import quad
from scipy.optimize import minimize

THETA = 0.3777166925720617
W0 = 0.3742861601411043
T0 = 1.7767928880613886
N = 15
TERRAIN = [0.0] * 7 + [0.075] + [0.0] * 7
ARRIVAL = N * T0


def half_time(w, phi):
    """T½(w, φ) = ∫₀^φ dx / √(w² + 4 sin²(x/2))."""
    value, _ = quad(lambda x: 1.0 / math.sqrt(w * w + 4.0 * math.sin(x / 2.0) ** 2), 0.0, phi)
    return value


def step(wk, wn, h):
    """(P, T, margins) of the step from wk to wn over a rise h at θ = THETA."""
    delta = math.asin(h / (2.0 * math.sin(THETA)))
    vm = math.sqrt(wk * wk + 4.0 * math.sin((THETA - delta) / 2.0) ** 2)
    vp = math.sqrt(wn * wn + 4.0 * math.sin((THETA + delta) / 2.0) ** 2)
    p = (vp - vm * math.cos(2.0 * THETA)) / math.sin(2.0 * THETA)
    t = half_time(wk, THETA - delta) + half_time(wn, THETA + delta)
    margins = (1.0 - wk * wk, math.cos(THETA - delta) - vm * vm, math.cos(THETA + delta) - vp * vp)
    return p, t, margins


def speeds(x):
    return [W0, *(float(v) for v in x), W0]


def cost(x):
    w = speeds(x)
    return sum(0.5 * step(w[k], w[k + 1], TERRAIN[k])[0] ** 2 for k in range(N))


def time_residual(x):
    w = speeds(x)
    return sum(step(w[k], w[k + 1], TERRAIN[k])[1] for k in range(N)) - ARRIVAL


def inequalities(x):
    w = speeds(x)
    out = []
    for k in range(N):
        p, _, margins = step(w[k], w[k + 1], TERRAIN[k])
        out.append(p)
        out.extend(margins)
    return np.array(out)


def solve():
    x0 = np.full(N - 1, W0)
    return minimize(
        cost,
        x0,
        method="SLSQP",
        bounds=[(1e-6, 1.0)] * (N - 1),
        constraints=[
            {"type": "eq", "fun": time_residual},
            {"type": "ineq", "fun": inequalities},
        ],
        options={"ftol": 1e-12, "maxiter": 500},
    )


def main():
    result = solve()
    times = []
    for _ in range(5):
        started = time.perf_counter()
        solve()
        times.append(time.perf_counter() - started)
    print(
        f"SLSQP: cost {result.fun:.15g}, time residual {time_residual(result.x):.3g}, "
        f"success {result.success} ({result.message}), {result.nit} iterations, "
        f"{result.nfev} cost evaluations; median {statistics.median(times) * 1e3:.1f} ms "
        f"over {len(times)} solves"
    )
    print("SLSQP speeds:", [round(w, 4) for w in speeds(result.x)])
    server = os.environ.get("SERVER")
    if server:
        body = {
            "nominal": {"human_speed_mps": 1.3},
            "measured_speed": W0,
            "horizon": N,
            "terrain": TERRAIN[:8],
            "arrival_time": ARRIVAL,
            "limits": {"min_half_angle": THETA, "max_half_angle": THETA},
        }
        request = urllib.request.Request(
            f"http://{server}/control/plan",
            data=json.dumps(body).encode(),
            headers={"content-type": "application/json"},
        )
        with urllib.request.urlopen(request, timeout=30) as response:
            plan = json.load(response)
        print(
            f"service: cost {plan['cost']:.15g}, time residual {plan['residuals']['time']:.3g}, "
            f"KKT residual {plan['optimality']['kkt_residual']:.3g}"
        )
        print("service speeds:", [round(s["measured_speed"], 4) for s in plan["steps"]] + [round(plan["final_speed"], 4)])
        print(f"cost difference SLSQP − service: {result.fun - plan['cost']:.3g}")


if __name__ == "__main__":
    main()
