#!/usr/bin/env python3
"""Reference tables for the compass-gait solver, computed independently with mpmath.

Run from the repository root:  python3 tests/reference/generate.py
(needs mpmath; e.g. /work/venv/bin/python tests/reference/generate.py).

Nothing here uses the solver's closed forms for the time integral (Carlson's R_F): the
half-step time is the quadrature

    T½(w, θ) = ∫₀^θ dx / √(w² + 4 sin²(x/2))

by mpmath.quad (tanh-sinh) at 50 significant digits, with the interval split geometrically
at w, 10w, 100w, ... so that the peak of width ~w near x = 0 (tiny w) is resolved. Each value
is checked against mpmath's own incomplete elliptic integral F(φ | m) (a different
algorithm: (2/w) F(θ/2 | −4/w²)) and the script stops if they disagree beyond 1e-30.

Every other quantity comes from the step map of MODEL.md evaluated in mpmath, and every
inverse problem (steady gaits, capture, push-off and step-length control) is solved by
mpmath.findroot on the step map itself, then its residual is checked.

Inputs are f64 values (written with repr, so they round-trip exactly); outputs are the
correctly rounded f64 of the high-precision value, again written with repr (17 significant
digits at most, shortest round-trip form).
"""

import csv
import math
import os
import random
import sys

import mpmath
from mpmath import mp, mpf

mp.dps = 50

HERE = os.path.dirname(os.path.abspath(__file__))
PI = mp.pi
MAX_FEASIBLE = mpmath.acos(mpf(2) / 3)  # Eqn 3 with wᵢ = 0


def f64(x):
    """repr of the f64 nearest to the mpf x."""
    return repr(float(x))


def near(x):
    """Two starting points for the secant method: mpmath's default second point is x + 1/4."""
    x = mpf(x)
    return (x, x * (1 + mpf("1e-8")))


def write(name, header, rows):
    path = os.path.join(HERE, name)
    with open(path, "w", newline="") as fh:
        out = csv.writer(fh, lineterminator="\n")
        out.writerow(header)
        for r in rows:
            out.writerow(r)
    print(f"wrote {len(rows):4d} rows to tests/reference/{name}")


# ---------------------------------------------------------------------------------------
# The half-step time, by quadrature.


def half_step_time(w, theta):
    w, theta = mpf(w), mpf(theta)
    if theta == 0:
        return mpf(0)
    integrand = lambda x: 1 / mpmath.sqrt(w * w + 4 * mpmath.sin(x / 2) ** 2)
    points = [mpf(0)]
    edge = w
    while edge < theta:
        points.append(edge)
        edge *= 10
    points.append(theta)
    value, err = mpmath.quad(integrand, points, error=True, maxdegree=10)
    if err > mpf(10) ** (-35) * value:
        sys.exit(f"quadrature error estimate {err} too large at w={w}, θ={theta}")
    # Independent check with mpmath's Legendre F (not used for the table).
    check = 2 / w * mpmath.ellipf(theta / 2, -4 / (w * w))
    if abs(check - value) > mpf(10) ** (-30) * value:
        sys.exit(f"quadrature {value} and ellipf {check} disagree at w={w}, θ={theta}")
    return value


# ---------------------------------------------------------------------------------------
# The step map (MODEL.md, Eqns 1, 3, 5, 7, 9–12).


def step_map(w, theta, p):
    """Every quantity of one step, in mpmath, and its status (as the solver's reason codes)."""
    w, theta, p = mpf(w), mpf(theta), mpf(p)
    s = mpmath.sin(theta / 2)
    v_minus = mpmath.sqrt(w * w + 4 * s * s)
    v_plus = p * mpmath.sin(2 * theta) + v_minus * mpmath.cos(2 * theta)
    cos_t = mpmath.cos(theta)
    margins = (1 - w * w, cos_t - v_minus**2, cos_t - v_plus**2)
    next_sq = v_plus**2 - 4 * s * s
    r = dict(v_minus=v_minus, v_plus=v_plus, margins=margins, next_sq=next_sq)
    # The order in which the walker meets the failures.
    if margins[0] <= 0 or margins[1] <= 0:
        r["status"] = "takeoff_before_heel_strike"
    elif p < 0:
        r["status"] = "negative_push_off"
    elif v_plus <= 0 or next_sq < 0:
        r["status"] = "falls_back"
    elif margins[2] <= 0:
        r["status"] = "takeoff_after_heel_strike"
    else:
        r["status"] = "ok"
    # Quantities that decide the status, for keeping rows off the boundaries.
    r["deciders"] = [margins[0], margins[1], p, v_plus, next_sq, margins[2]]
    return r


def next_speed(w, theta, p):
    r = step_map(w, theta, p)
    return mpmath.sqrt(r["next_sq"])


def full_step(w, theta, p):
    r = step_map(w, theta, p)
    if r["status"] != "ok":
        return r
    w, theta, p = mpf(w), mpf(theta), mpf(p)
    w1 = mpmath.sqrt(r["next_sq"])
    t1 = half_step_time(w, theta)
    t2 = half_step_time(w1, theta)
    d = 2 * mpmath.sin(theta)
    work = p * p / 2
    r.update(
        next_speed=w1,
        first_half_time=t1,
        second_half_time=t2,
        step_time=t1 + t2,
        step_length=d,
        speed=d / (t1 + t2),
        push_off_work=work,
        collision_loss=(r["v_minus"] ** 2 + p * p - r["v_plus"] ** 2) / 2,
        cost_of_transport=work / d,
    )
    return r


def near_boundary(r, gap=mpf("1e-6")):
    return any(abs(x) < gap for x in r["deciders"])


# ---------------------------------------------------------------------------------------
# Steady gaits: fixed points of the step map.


def steady_push_off(theta, w):
    """P with next_speed(w, θ, P) = w, by findroot on the step map."""
    theta, w = mpf(theta), mpf(w)
    guess = mpmath.tan(theta) * w + mpf("0.1")
    s2 = 4 * mpmath.sin(theta / 2) ** 2
    p = mpmath.findroot(lambda p: step_map(w, theta, p)["v_plus"] ** 2 - s2 - w * w, near(guess))
    assert abs(next_speed(w, theta, p) - w) < mpf(10) ** (-40)
    return p


def steady_speed_from_push_off(theta, p, guess):
    """w with next_speed(w, θ, P) = w."""
    theta, p = mpf(theta), mpf(p)
    s2 = 4 * mpmath.sin(theta / 2) ** 2
    # In terms of v = v⁻ = √(w² + 4 sin²(θ/2)) the fixed point v⁺ = v⁻ is linear in v,
    # so the search converges from any start; then w = √(v² − 4 sin²(θ/2)).
    v_of_w = lambda w: mpmath.sqrt(w * w + s2)
    w_of_v = lambda v: mpmath.sqrt(v * v - s2)
    v = mpmath.findroot(lambda v: step_map(w_of_v(v), theta, p)["v_plus"] - v, near(v_of_w(mpf(guess))))
    w = w_of_v(v)
    assert abs(next_speed(w, theta, p) - w) < mpf(10) ** (-40)
    return w


def gait(theta, w):
    theta, w = mpf(theta), mpf(w)
    p = steady_push_off(theta, w)
    t = 2 * half_step_time(w, theta)
    d = 2 * mpmath.sin(theta)
    return dict(half_angle=theta, midstance_speed=w, push_off=p, step_length=d, step_time=t, speed=d / t)


def solve_steady(kind_a, a, kind_b, b, theta_guess, w_guess):
    """The gait with quantity kind_a = a and kind_b = b, by findroot in one unknown."""
    given = {kind_a: mpf(a), kind_b: mpf(b)}
    theta = None
    if "half_angle" in given:
        theta = given["half_angle"]
    elif "interleg_angle" in given:
        theta = given["interleg_angle"] / 2
    elif "step_length" in given:
        theta = mpmath.asin(given["step_length"] / 2)
    elif "speed" in given and "step_time" in given:
        theta = mpmath.asin(given["speed"] * given["step_time"] / 2)

    def residual_of(th, w):
        g = dict(half_angle=th, midstance_speed=w)
        for k, v in given.items():
            if k in ("half_angle", "interleg_angle", "step_length", "midstance_speed"):
                continue
            if k == "push_off":
                g[k] = steady_push_off(th, w)
            elif k == "step_time":
                g[k] = 2 * half_step_time(w, th)
            elif k == "speed":
                g[k] = 2 * mpmath.sin(th) / (2 * half_step_time(w, th))
            return g[k] - v
        raise AssertionError("no equation")

    if theta is not None:
        if "midstance_speed" in given:
            w = given["midstance_speed"]
        elif "push_off" in given:
            w = steady_speed_from_push_off(theta, given["push_off"], w_guess)
        else:
            # the other given quantity is speed or step time
            w = mpmath.findroot(lambda w: residual_of(theta, w), near(w_guess))
    elif "midstance_speed" in given:
        w = given["midstance_speed"]
        theta = mpmath.findroot(lambda th: residual_of(th, w), near(theta_guess))
    else:
        # push-off with speed or step time: w follows from (θ, P), θ from the other.
        p = given["push_off"]
        other = "speed" if "speed" in given else "step_time"
        w_of = lambda th: steady_speed_from_push_off(th, p, w_guess)

        def res(th):
            w = w_of(th)
            t = 2 * half_step_time(w, th)
            value = 2 * mpmath.sin(th) / t if other == "speed" else t
            return value - given[other]

        theta = mpmath.findroot(res, near(theta_guess))
        w = w_of(theta)
    g = gait(theta, w)
    # Every given quantity is reproduced.
    for k, v in given.items():
        got = g["half_angle"] * 2 if k == "interleg_angle" else g[k]
        assert abs(got - v) < mpf(10) ** (-35) * (1 + abs(v)), (k, got, v)
    return g


def value_of(g, k):
    return g["half_angle"] * 2 if k == "interleg_angle" else g[k]


# ---------------------------------------------------------------------------------------
# The tables.


def table_half_step_time():
    ws = [10 ** (-6 + 7 * k / 19) for k in range(20)]  # 1e-6 … 10
    ws += [0.3702, 0.370176, 0.99, 0.999999, 1.0, 1.000001, 1.2]
    top = math.pi / 2 - 0.01
    thetas = [10 ** (-8 + (8 + math.log10(top)) * k / 13) for k in range(14)]  # 1e-8 … π/2 − 0.01
    thetas += [0.3754, 0.375400]
    thetas = sorted(set(thetas))
    rows = []
    for w in ws:
        for th in thetas:
            rows.append([repr(w), repr(th), f64(half_step_time(w, th))])
    write("half_step_time.csv", ["w", "theta", "half_step_time"], rows)


STEP_FIELDS = [
    "before_heel_strike_speed",
    "after_heel_strike_speed",
    "next_speed",
    "first_half_time",
    "second_half_time",
    "step_time",
    "step_length",
    "speed",
    "push_off_work",
    "collision_loss",
    "cost_of_transport",
    "ground_force_midstance",
    "ground_force_before_heel_strike",
    "ground_force_after_heel_strike",
]


def table_step_map():
    rng = random.Random(20240601)
    inputs = [
        (0.3702, 0.3754, 0.2072),  # §5.1 gait, rounded
        (0.370176, 0.3754006, 0.207153),
        (0.5, 1e-6, 0.3),
        (0.2, 0.6, 0.0),  # falls back
        (0.9, 0.3, 0.1),  # takes off before heel-strike
        (0.3, 0.3, -0.1),  # negative push-off
        (0.3, 0.3, 2.0),  # takes off after heel-strike
        (0.3, 0.3, 0.0),
        (0.05, 0.02, 0.0),
        (0.99, 0.005, 0.004),
        (1e-3, 0.1, 0.1),
        (0.3702, 0.3754, 0.2072 * (1 + 1e-9)),
    ]
    while len(inputs) < 90:
        w = rng.uniform(0.005, 0.995)
        th = rng.uniform(0.002, 0.84)
        p = rng.uniform(0.0, 0.7) if rng.random() < 0.9 else rng.uniform(-0.2, 0.0)
        inputs.append((w, th, p))
    rows = []
    for w, th, p in inputs:
        r = full_step(w, th, p)
        if near_boundary(r):
            continue
        if r["status"] == "ok":
            g = r["margins"]
            vals = [
                r["v_minus"],
                r["v_plus"],
                r["next_speed"],
                r["first_half_time"],
                r["second_half_time"],
                r["step_time"],
                r["step_length"],
                r["speed"],
                r["push_off_work"],
                r["collision_loss"],
                r["cost_of_transport"],
                g[0],
                g[1],
                g[2],
            ]
            rows.append([repr(w), repr(th), repr(p), "ok"] + [f64(v) for v in vals])
        else:
            rows.append([repr(w), repr(th), repr(p), r["status"]] + [""] * len(STEP_FIELDS))
    write("step_map.csv", ["w", "theta", "push_off", "status"] + STEP_FIELDS, rows)


def table_steady():
    # True gaits (θ, w) inside the corrected Eqn 14, 3 cos θ − 2 > w²; the given pair is
    # rounded to f64 and the gait re-solved exactly for those f64 values.
    gaits = [
        ("0.3754004", "0.3701764"),
        ("0.1", "0.2"),
        ("0.6", "0.5"),
        ("0.05", "0.9"),
        ("0.7", "0.2"),
        ("0.25", "0.05"),
        ("0.02", "0.6"),
        ("0.45", "0.001"),
    ]
    angle_kinds = ["half_angle", "interleg_angle", "step_length"]
    others = ["midstance_speed", "push_off", "speed", "step_time"]
    pairs = []
    for k, o in enumerate(others):
        for j in range(3):  # each angle kind with each other quantity
            pairs.append((angle_kinds[(k + j) % 3], o))
    for i, a in enumerate(others):
        for b in others[i + 1 :]:
            pairs.append((a, b))
            pairs.append((b, a))  # both orders
    rows = []
    for n, (ka, kb) in enumerate(pairs):
        th_s, w_s = gaits[n % len(gaits)]
        truth = gait(mpf(th_s), mpf(w_s))
        a = float(value_of(truth, ka))
        b = float(value_of(truth, kb))
        g = solve_steady(ka, a, kb, b, truth["half_angle"], truth["midstance_speed"])
        out = [g[k] for k in ("half_angle", "midstance_speed", "push_off", "step_length", "step_time", "speed")]
        rows.append([ka, repr(a), kb, repr(b)] + [f64(v) for v in out])
    # The §5.1 human gait: V₀ = 1.3/√10, D₀ = 1.25 V₀^0.6 (computed in f64 as the solver does).
    v0 = 1.3 / math.sqrt(10.0 * 1.0)
    d0 = 1.25 * v0**0.6
    g = solve_steady("step_length", d0, "speed", v0, mpf("0.3754"), mpf("0.3702"))
    out = [g[k] for k in ("half_angle", "midstance_speed", "push_off", "step_length", "step_time", "speed")]
    rows.append(["step_length", repr(d0), "speed", repr(v0)] + [f64(v) for v in out])
    header = ["first", "first_value", "second", "second_value"]
    header += ["half_angle", "midstance_speed", "push_off", "step_length", "step_time", "speed"]
    write("steady.csv", header, rows)


def table_capture():
    speeds = [1e-4, 0.001, 0.01, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.3702, 0.4, 0.45, 0.5]
    speeds += [0.55, 0.6, 0.65, 0.7, 0.72, 0.75, 0.77, 0.78, 0.785]
    speeds += [0.8, 0.9, 0.99]  # no capture step: the root breaks Eqn 3
    rows = []
    for w in speeds:
        wm = mpf(w)
        # P = 0 and wᵢ₊₁ = 0: v⁺(wᵢ, θ, 0) = 2 sin(θ/2). Bracketed on (0, π/4).
        g = lambda th: step_map(wm, th, 0)["v_plus"] - 2 * mpmath.sin(th / 2)
        th = mpmath.findroot(g, (mpf("1e-30"), PI / 4), solver="anderson")
        assert abs(g(th)) < mpf(10) ** (-40)
        r = step_map(wm, th, 0)
        m = r["margins"]
        after = mpmath.cos(th) - 4 * mpmath.sin(th / 2) ** 2
        if m[1] <= 0 or m[0] <= 0:
            rows.append([repr(w), "takeoff_before_heel_strike", f64(th), "", "", "", f64(m[1]), ""])
            continue
        t1 = half_step_time(wm, th)
        rows.append(
            [repr(w), "ok", f64(th), f64(2 * mpmath.sin(th)), f64(r["v_minus"]), f64(t1), f64(m[1]), f64(after)]
        )
    # The largest capturable speed: the capture root lands on the Eqn 3 boundary.
    def boundary(w):
        g = lambda th: step_map(w, th, 0)["v_plus"] - 2 * mpmath.sin(th / 2)
        th = mpmath.findroot(g, (mpf("1e-30"), PI / 4), solver="anderson")
        return step_map(w, th, 0)["margins"][1]

    w_max = mpmath.findroot(boundary, (mpf("0.7"), mpf("0.85")), solver="anderson")
    print(f"largest capturable mid-stance speed: {mpmath.nstr(w_max, 20)}")
    header = ["speed", "status", "half_angle", "step_length", "before_heel_strike_speed"]
    header += ["first_half_time", "ground_force_before_heel_strike", "ground_force_after_heel_strike"]
    write("capture.csv", header, rows)


def table_push_off():
    """The push-off P with next_speed(wᵢ, θ, P) = w*, by findroot on the step map."""
    theta0 = 0.3754004
    cases = [
        (0.3, 0.3701764, theta0),
        (0.35, 0.3701764, theta0),
        (0.36, 0.3701764, theta0),
        (0.37, 0.3701764, theta0),
        (0.3701763, 0.3701764, theta0),
        (0.3701764, 0.3701764, theta0),
        (0.38, 0.3701764, theta0),
        (0.4, 0.3701764, theta0),
        (0.45, 0.3701764, theta0),
        (0.5, 0.3701764, theta0),
        (0.1, 0.3701764, theta0),
        (0.01, 0.3701764, theta0),
        (0.2, 0.6, 0.2),
        (0.6, 0.2, 0.5),
        (0.05, 0.05 * (1 + 1e-12), 0.1),
        (0.5, 0.5, 1e-6),
        (0.5, 0.51, 1e-4),
        (0.7, 0.69, 0.3),
        (0.8, 0.3, 0.45),
        (0.1, 0.9, 0.05),
        (0.9, 0.9, 0.2),
        (0.25, 0.15, 0.3),
        (0.4, 0.35, 0.01),  # negative push-off needed
    ]
    rows = []
    for wi, wt, th in cases:
        wim, wtm, thm = mpf(wi), mpf(wt), mpf(th)
        target = lambda p: step_map(wim, thm, p)["v_plus"] - mpmath.sqrt(wtm**2 + 4 * mpmath.sin(thm / 2) ** 2)
        p = mpmath.findroot(target, mpf("0.2"))
        assert abs(target(p)) < mpf(10) ** (-40)
        r = step_map(wim, thm, p)
        rows.append([repr(wi), repr(wt), repr(th), f64(p), r["status"] if not near_boundary(r, mpf("1e-12")) else "boundary"])
    write("push_off_control.csv", ["measured_speed", "target_speed", "half_angle", "push_off", "status"], rows)


def table_step_length():
    """Every θ in (0, arccos(2/3)) with next_speed(wᵢ, θ, P₀) = w*, and which are feasible.

    Each case names a nominal half-angle θ₀ (step-length control keeps the feasible root
    nearest it) such that (θ₀, P₀) is a feasible steady gait.
    """
    theta0 = 0.3754004
    cases = [
        (0.3, 0.3701764, 0.2071528, theta0),
        (0.36, 0.3701764, 0.2071528, theta0),
        (0.3701, 0.3701764, 0.2071528, theta0),
        (0.38, 0.3701764, 0.2071528, theta0),
        (0.45, 0.3701764, 0.2071528, theta0),
        (0.55, 0.3701764, 0.2071528, theta0),
        (0.2, 0.5, 0.3, theta0),
        (0.6, 0.4, 0.1, 0.3),
        (0.45, 0.5, 0.2, theta0),
        (0.3, 0.32, 0.2, 0.3),
    ]
    rows = []
    n = 4000
    for wi, wt, p, th0 in cases:
        # The nominal gait exists: w₀ from (θ₀, P₀) inside the corrected Eqn 14.
        w0 = steady_speed_from_push_off(mpf(th0), mpf(p), mpf("0.3"))
        assert 3 * mpmath.cos(th0) - 2 - w0**2 > mpf("0.01"), (th0, p, w0)
        wim, wtm, pm = mpf(wi), mpf(wt), mpf(p)
        g = lambda th: step_map(wim, th, pm)["v_plus"] - mpmath.sqrt(wtm**2 + 4 * mpmath.sin(th / 2) ** 2)
        # Dense scan in θ (log-spaced near 0, where the tiny root sits), then bracketed refinement.
        log_grid = [MAX_FEASIBLE * mpf(10) ** (-8 + 8 * mpf(k) / 400) for k in range(400)]
        grid = sorted(set(log_grid + [MAX_FEASIBLE * mpf(k) / n for k in range(1, n)]))
        vals = [g(t) for t in grid]
        found = 0
        for (a, fa), (b, fb) in zip(zip(grid, vals), zip(grid[1:], vals[1:])):
            if fa == 0 or fa * fb < 0:
                th = mpmath.findroot(g, (a, b), solver="anderson")
                assert abs(g(th)) < mpf(10) ** (-35)
                r = step_map(wim, th, pm)
                status = r["status"] if not near_boundary(r, mpf("1e-9")) else "boundary"
                rows.append([repr(wi), repr(wt), repr(p), repr(th0), f64(th), status])
                found += 1
        if found == 0:
            rows.append([repr(wi), repr(wt), repr(p), repr(th0), "", "none"])
    header = ["measured_speed", "target_speed", "push_off", "nominal_half_angle", "half_angle", "status"]
    write("step_length_roots.csv", header, rows)


def table_extremes():
    """The ends of the double range: T½ of a walker nearly at rest (w down to the smallest
    subnormal), the capture step of a very slow walker, and R_F at huge arguments."""
    rows = []
    at_rest = [(w, th) for w in (1e-20, 1e-100, 1e-200) for th in (1e-12, 0.3, 0.8)]
    at_rest += [(1e-300, 0.3), (1e-300, 0.8)]
    subnormal = [(5e-324, 0.3), (1e-320, 0.3), (1e-315, 0.3), (sys.float_info.min, 5.410073927233598e-14)]
    for w, th in at_rest + subnormal:
        rows.append(["half_step_time", repr(w), repr(th), "", f64(half_step_time(w, th))])
    for w in (1e-12, 1e-16, 1e-20, 1e-22):
        wm = mpf(w)
        # The capture condition squared (no cancellation): w cos 2θ = 2 sin(θ/2) sin 2θ,
        # bracketed around θ ≈ √(w/2); checked on the unsquared step map.
        g = lambda th: wm * mpmath.cos(2 * th) - 2 * mpmath.sin(th / 2) * mpmath.sin(2 * th)
        guess = mpmath.sqrt(wm / 2)
        th = mpmath.findroot(g, (guess / 2, guess * 2), solver="anderson")
        unsquared = step_map(wm, th, 0)["v_plus"] - 2 * mpmath.sin(th / 2)
        assert abs(unsquared) < mpf(10) ** (-40) * th, (w, unsquared)
        rows.append(["capture", repr(w), "", "", f64(th)])
    x, y, z = mpf(0), mpf(1e290), mpf(sys.float_info.max)
    rows.append(["carlson_rf", repr(0.0), repr(1e290), repr(sys.float_info.max), f64(mpmath.elliprf(x, y, z))])
    write("extremes.csv", ["kind", "a", "b", "c", "value"], rows)


# ---------------------------------------------------------------------------------------
# Terrain (MODEL.md, "Terrain"): the step map with unequal stance angles θ − δ and θ + δ.


def chord_angle(theta, h):
    """δ = asin(h / (2 sin θ)), or None when the step is too steep (|h| ≥ 2 sin θ or |δ| ≥ θ)."""
    theta, h = mpf(theta), mpf(h)
    x = h / (2 * mpmath.sin(theta))
    if abs(x) >= 1:
        return None
    d = mpmath.asin(x)
    return d if abs(d) < theta else None


def terrain_step_map(w, theta, p, delta):
    """The step map with chord angle δ: stance angles θ − δ before and θ + δ after heel-strike."""
    w, theta, p, delta = mpf(w), mpf(theta), mpf(p), mpf(delta)
    before, after = theta - delta, theta + delta
    v_minus = mpmath.sqrt(w * w + 4 * mpmath.sin(before / 2) ** 2)
    v_plus = p * mpmath.sin(2 * theta) + v_minus * mpmath.cos(2 * theta)
    margins = (1 - w * w, mpmath.cos(before) - v_minus**2, mpmath.cos(after) - v_plus**2)
    next_sq = v_plus**2 - 4 * mpmath.sin(after / 2) ** 2
    r = dict(v_minus=v_minus, v_plus=v_plus, margins=margins, next_sq=next_sq)
    if margins[0] <= 0 or margins[1] <= 0:
        r["status"] = "takeoff_before_heel_strike"
    elif p < 0:
        r["status"] = "negative_push_off"
    elif v_plus <= 0 or next_sq < 0:
        r["status"] = "falls_back"
    elif margins[2] <= 0:
        r["status"] = "takeoff_after_heel_strike"
    else:
        r["status"] = "ok"
    r["deciders"] = [margins[0], margins[1], p, v_plus, next_sq, margins[2]]
    return r


def terrain_full_step(w, theta, p, delta):
    r = terrain_step_map(w, theta, p, delta)
    if r["status"] != "ok":
        return r
    w, theta, p, delta = mpf(w), mpf(theta), mpf(p), mpf(delta)
    w1 = mpmath.sqrt(r["next_sq"])
    t1 = half_step_time(w, theta - delta)
    t2 = half_step_time(w1, theta + delta)
    d = 2 * mpmath.sin(theta) * mpmath.cos(delta)
    work = p * p / 2
    r.update(
        next_speed=w1,
        first_half_time=t1,
        second_half_time=t2,
        step_time=t1 + t2,
        step_length=d,
        rise=2 * mpmath.sin(theta) * mpmath.sin(delta),
        speed=d / (t1 + t2),
        push_off_work=work,
        collision_loss=(r["v_minus"] ** 2 + p * p - r["v_plus"] ** 2) / 2,
        height_gain=mpmath.cos(theta - delta) - mpmath.cos(theta + delta),
        cost_of_transport=work / d,
    )
    return r


TERRAIN_FIELDS = [
    "before_heel_strike_speed",
    "after_heel_strike_speed",
    "next_speed",
    "first_half_time",
    "second_half_time",
    "step_time",
    "step_length",
    "rise",
    "speed",
    "push_off_work",
    "collision_loss",
    "height_gain",
    "cost_of_transport",
    "ground_force_midstance",
    "ground_force_before_heel_strike",
    "ground_force_after_heel_strike",
]


def table_terrain_step_map():
    """The step map onto a step height h (δ = asin(h/(2 sin θ))) or along a slope (δ = γ)."""
    rng = random.Random(20251216)
    inputs = [
        ("step", 0.3701764, 0.3754004, 0.2071528, 0.075),  # the §5.1 gait onto a 7.5 cm curb
        ("step", 0.3701764, 0.3754004, 0.2071528, -0.075),
        ("step", 0.3701764, 0.3754004, 0.3, 0.1),
        ("step", 0.5, 0.3, 0.2, 1e-9),  # nearly level
        ("step", 0.4, 0.2, 0.3, 0.079),  # nearly too steep: 2 sin²θ = 0.0789…
        ("step", 0.4, 0.2, 0.3, 0.08),  # too steep
        ("step", 0.4, 0.6, 0.3, 0.9),  # too steep: |h| ≥ 2 sin²θ
        ("step", 0.2, 0.4, 0.0, 0.05),  # falls back: no push-off, up a step
        ("step", 0.9, 0.4, 0.1, -0.05),  # takes off before heel-strike
        ("step", 0.3, 0.3, 2.0, 0.02),  # takes off after
        ("slope", 0.3, 0.3, 0.0, -0.05),
        ("slope", 0.3, 0.3, 0.25, 0.05),
        ("slope", 0.3, 0.05, 0.25, 0.06),  # too steep: |γ| ≥ θ
    ]
    while len(inputs) < 110:
        w = rng.uniform(0.005, 0.995)
        th = rng.uniform(0.02, 0.84)
        p = rng.uniform(0.0, 0.8) if rng.random() < 0.9 else rng.uniform(-0.2, 0.0)
        if rng.random() < 0.6:
            top = 2 * math.sin(th) ** 2
            h = rng.uniform(-top, top) if rng.random() < 0.8 else rng.uniform(-0.2, 0.2)
            inputs.append(("step", w, th, p, h))
        else:
            inputs.append(("slope", w, th, p, rng.uniform(-th, th) if rng.random() < 0.9 else rng.uniform(-0.3, 0.3)))
    rows = []
    for kind, w, th, p, g in inputs:
        delta = chord_angle(th, g) if kind == "step" else (mpf(g) if abs(g) < th else None)
        if delta is None:
            rows.append([kind, repr(g), repr(w), repr(th), repr(p), "step_too_steep"] + [""] * len(TERRAIN_FIELDS))
            continue
        if abs(abs(delta) - mpf(th)) < mpf("1e-6"):
            continue
        r = terrain_full_step(w, th, p, delta)
        if near_boundary(r):
            continue
        if r["status"] == "ok":
            m = r["margins"]
            vals = [r["v_minus"], r["v_plus"], r["next_speed"], r["first_half_time"], r["second_half_time"],
                    r["step_time"], r["step_length"], r["rise"], r["speed"], r["push_off_work"],
                    r["collision_loss"], r["height_gain"], r["cost_of_transport"], m[0], m[1], m[2]]
            rows.append([kind, repr(g), repr(w), repr(th), repr(p), "ok"] + [f64(v) for v in vals])
        else:
            rows.append([kind, repr(g), repr(w), repr(th), repr(p), r["status"]] + [""] * len(TERRAIN_FIELDS))
    write("terrain_step_map.csv", ["ground", "value", "w", "theta", "push_off", "status"] + TERRAIN_FIELDS, rows)


def slope_time(w, theta, g):
    return half_step_time(w, theta - g) + half_step_time(w, theta + g)


def slope_push_off(theta, w, g):
    """P with next_speed(w, θ, P) = w on the slope γ, by findroot on the terrain step map."""
    theta, w, g = mpf(theta), mpf(w), mpf(g)
    s2 = 4 * mpmath.sin((theta + g) / 2) ** 2
    guess = mpmath.tan(theta) * w + mpf("0.1")
    p = mpmath.findroot(lambda p: terrain_step_map(w, theta, p, g)["v_plus"] ** 2 - s2 - w * w, near(guess))
    return p


def slope_gait(theta, w, g):
    theta, w, g = mpf(theta), mpf(w), mpf(g)
    p = slope_push_off(theta, w, g)
    t = slope_time(w, theta, g)
    d = 2 * mpmath.sin(theta) * mpmath.cos(g)
    return dict(half_angle=theta, midstance_speed=w, push_off=p, step_length=d, step_time=t, speed=d / t)


def slope_speed_from_push_off(theta, p, g, guess):
    """w with next_speed(w, θ, P) = w on the slope: findroot in v = v⁻ (linear-ish there)."""
    theta, p, g = mpf(theta), mpf(p), mpf(g)
    s_b = 4 * mpmath.sin((theta - g) / 2) ** 2
    s_a = 4 * mpmath.sin((theta + g) / 2) ** 2
    w_of_v = lambda v: mpmath.sqrt(v * v - s_b)
    # v⁺ = √(v² − s_b + s_a) must equal P sin 2θ + v cos 2θ.
    f = lambda v: p * mpmath.sin(2 * theta) + v * mpmath.cos(2 * theta) - mpmath.sqrt(v * v - s_b + s_a)
    v = mpmath.findroot(f, near(mpmath.sqrt(mpf(guess) ** 2 + s_b)))
    return w_of_v(v)


def solve_slope(kind_a, a, kind_b, b, theta_guess, w_guess, g):
    """The gait on slope γ with kind_a = a and kind_b = b, by findroot in one unknown."""
    g = mpf(g)
    given = {kind_a: mpf(a), kind_b: mpf(b)}
    theta = None
    if "half_angle" in given:
        theta = given["half_angle"]
    elif "interleg_angle" in given:
        theta = given["interleg_angle"] / 2
    elif "step_length" in given:
        theta = mpmath.asin(given["step_length"] / (2 * mpmath.cos(g)))
    elif "speed" in given and "step_time" in given:
        theta = mpmath.asin(given["speed"] * given["step_time"] / (2 * mpmath.cos(g)))

    def value(k, th, w):
        if k == "push_off":
            return slope_push_off(th, w, g)
        if k == "step_time":
            return slope_time(w, th, g)
        if k == "speed":
            return 2 * mpmath.sin(th) * mpmath.cos(g) / slope_time(w, th, g)
        raise AssertionError(k)

    others = [k for k in given if k not in ("half_angle", "interleg_angle", "step_length", "midstance_speed")]
    if theta is not None:
        if "midstance_speed" in given:
            w = given["midstance_speed"]
        elif "push_off" in given:
            w = slope_speed_from_push_off(theta, given["push_off"], g, w_guess)
        else:
            k = others[0]
            w = mpmath.findroot(lambda w: value(k, theta, w) - given[k], near(w_guess))
    elif "midstance_speed" in given:
        w = given["midstance_speed"]
        k = others[0]
        theta = mpmath.findroot(lambda th: value(k, th, w) - given[k], near(theta_guess))
    else:
        p = given["push_off"]
        other = "speed" if "speed" in given else "step_time"
        w_of = lambda th: slope_speed_from_push_off(th, p, g, w_guess)
        theta = mpmath.findroot(lambda th: value(other, th, w_of(th)) - given[other], near(theta_guess))
        w = w_of(theta)
    out = slope_gait(theta, w, g)
    for k, v in given.items():
        got = out["half_angle"] * 2 if k == "interleg_angle" else out[k]
        assert abs(got - v) < mpf(10) ** (-30) * (1 + abs(v)), (k, got, v)
    # A fixed point of the terrain map.
    r = terrain_step_map(w, theta, out["push_off"], g)
    assert abs(mpmath.sqrt(r["next_sq"]) - w) < mpf(10) ** (-30)
    return out


def table_slope_steady():
    """Steady gaits on slopes from every pair kind, and passive gaits down slopes (P = 0)."""
    truths = [
        ("0.3754004", "0.3701764", "0.05"),
        ("0.3754004", "0.3701764", "-0.05"),
        ("0.5", "0.4", "0.1"),
        ("0.3", "0.3", "-0.05"),
        ("0.6", "0.3", "0.2"),
        ("0.25", "0.5", "-0.02"),
        ("0.45", "0.15", "0.01"),
    ]
    angle_kinds = ["half_angle", "interleg_angle", "step_length"]
    others = ["midstance_speed", "push_off", "speed", "step_time"]
    pairs = []
    for k, o in enumerate(others):
        for j in range(3):
            pairs.append((angle_kinds[(k + j) % 3], o))
    for i, a in enumerate(others):
        for b in others[i + 1 :]:
            pairs.append((a, b))
            pairs.append((b, a))
    rows = []
    outs = ("half_angle", "midstance_speed", "push_off", "step_length", "step_time", "speed")
    for n, (ka, kb) in enumerate(pairs):
        th_s, w_s, g_s = truths[n % len(truths)]
        g = float(g_s)
        truth = slope_gait(mpf(th_s), mpf(w_s), mpf(g))
        # A feasible gait (P₀ > 0, every margin positive) on the branch of (θ₀, P₀) that is
        # stable with θ and P fixed (v⁻ sin 2θ ≥ P cos 2θ), which the solver reports.
        r = terrain_step_map(truth["midstance_speed"], truth["half_angle"], truth["push_off"], mpf(g))
        assert truth["push_off"] > 0 and min(r["margins"]) > 0, (th_s, w_s, g_s)
        two = 2 * truth["half_angle"]
        assert r["v_minus"] * mpmath.sin(two) >= truth["push_off"] * mpmath.cos(two), (th_s, w_s, g_s)
        a, b = float(value_of(truth, ka)), float(value_of(truth, kb))
        out = solve_slope(ka, a, kb, b, truth["half_angle"], truth["midstance_speed"], mpf(g))
        rows.append([repr(g), ka, repr(a), kb, repr(b)] + [f64(out[k]) for k in outs])
    # Passive gaits: P = 0 down a slope; w from the fixed point, checked against the closed
    # form v⁺² = cot² 2θ · 4 sin θ sin|γ|.
    for th, g in [(0.3, -0.05), (0.2, -0.01), (0.4, -0.1), (0.1, -0.002), (0.25, -0.05), (0.5, -0.2)]:
        thm, gm = mpf(th), mpf(g)
        v_plus = mpmath.sqrt(4 * mpmath.sin(thm) * mpmath.sin(-gm)) / mpmath.tan(2 * thm)
        w = mpmath.sqrt(v_plus**2 - 4 * mpmath.sin((thm + gm) / 2) ** 2)
        out = slope_gait(thm, w, gm)
        assert abs(out["push_off"]) < mpf(10) ** (-30), out["push_off"]
        out["push_off"] = mpf(0)
        rows.append([repr(g), "half_angle", repr(th), "push_off", repr(0.0)] + [f64(out[k]) for k in outs])
    header = ["slope", "first", "first_value", "second", "second_value"] + list(outs)
    write("slope_steady.csv", header, rows)


def main():
    print(f"mpmath {mpmath.__version__}, {mp.dps} significant digits")
    table_half_step_time()
    table_step_map()
    table_steady()
    table_capture()
    table_push_off()
    table_step_length()
    table_extremes()
    table_terrain_step_map()
    table_slope_steady()


if __name__ == "__main__":
    main()
