"""The gait computations written the paper's way: the step time by numerical quadrature
(Eqn 4, "which we solve using numerical quadrature"), every inverse problem by a general
bracketed root finder (SciPy `quad` and `brentq`). This is what a user would write instead of
calling the service; bench/peer/compare.py times it against the Rust solver."""
from math import asin, cos, sin, sqrt, tan

from scipy.integrate import quad
from scipy.optimize import brentq

QUAD = dict(epsabs=1e-14, epsrel=1e-13, limit=200)
ROOT = dict(xtol=1e-15, rtol=8.9e-16, maxiter=200)


def v_minus(w, th):
    """Eqn 1."""
    return sqrt(w * w + 2.0 * (1.0 - cos(th)))


def half_step_time(w, th):
    """Eqn 4, by adaptive quadrature."""
    return quad(lambda x: 1.0 / sqrt(w * w + 2.0 * (1.0 - cos(x))), 0.0, th, **QUAD)[0]


def next_speed(w, th, p):
    """Eqn 9 (None when the walker does not reach the next mid-stance)."""
    vp = p * sin(2 * th) + v_minus(w, th) * cos(2 * th)
    sq = vp * vp - 2.0 * (1.0 - cos(th))
    return sqrt(sq) if vp > 0 and sq > 0 else None


def steady_from_length_speed(d, v):
    """§5.1: θ₀ from D₀ (Eqn 10), w₀ from T₀ = D₀/V₀ = 2 T½(w₀, θ₀) by brentq, P₀ by Eqn 13."""
    th = asin(d / 2.0)
    t = d / v
    w = brentq(lambda w: 2.0 * half_step_time(w, th) - t, 1e-6, 10.0, **ROOT)
    p = tan(th) * v_minus(w, th)
    return {"half_angle": th, "midstance_speed": w, "push_off": p, "step_time": 2.0 * half_step_time(w, th)}


def push_off_control(th0, wi, wt):
    """§5.3.1 as the paper does it ("we ... try to find the impulse Pᵢ such that
    θ̇ᵢ₊₁ = θ̇₀ with θᵢ = θ₀"): θ = θ₀, P by brentq on Eqn 9, the step time by quadrature."""
    def f(p):
        vp = p * sin(2 * th0) + v_minus(wi, th0) * cos(2 * th0)
        return vp - v_minus(wt, th0)
    p = brentq(f, -10.0, 10.0, **ROOT)
    w_next = next_speed(wi, th0, p)
    return {"half_angle": th0, "push_off": p, "next_speed": w_next,
            "step_time": half_step_time(wi, th0) + half_step_time(w_next, th0)}


def step_length_control(th0, p0, wi, wt):
    """§5.3.2: P = P₀, θ by brentq on Eqn 9 = wt, bracketed by a scan around θ₀ (the root
    nearest θ₀), the step time by quadrature."""
    def f(th):
        vp = p0 * sin(2 * th) + v_minus(wi, th) * cos(2 * th)
        return vp - v_minus(wt, th)
    grid = [th0 * (1 + 0.05 * k) for k in range(-19, 40)]
    grid = [t for t in grid if 1e-6 < t < 0.84]
    best = None
    for a, b in zip(grid, grid[1:]):
        if f(a) * f(b) <= 0:
            r = brentq(f, a, b, **ROOT)
            if best is None or abs(r - th0) < abs(best - th0):
                best = r
    if best is None:
        return None
    w_next = next_speed(wi, best, p0)
    return {"half_angle": best, "push_off": p0, "next_speed": w_next,
            "step_time": half_step_time(wi, best) + half_step_time(w_next, best)}


def capture(wi):
    """§5.5: P = 0, wᵢ₊₁ = 0: θ by brentq on v⁻ cos 2θ = 2 sin(θ/2)."""
    th = brentq(lambda th: v_minus(wi, th) * cos(2 * th) - 2 * sin(th / 2), 1e-12, 0.785, **ROOT)
    return {"half_angle": th, "step_length": 2 * sin(th)}
