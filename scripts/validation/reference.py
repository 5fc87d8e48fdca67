"""Reference solutions of the validation report.

The exact solutions are those of scripts/plot_run.py (Python twins of
common/analytic.{h,cc}, documented in docs/analytic.md): Ritter (seed eq. 9),
Stoker (eq. 11), the Whitham/Chanson friction front. Added here: the Montes
fit (eq. 12), arrival times with the seed's 1 cm threshold, the path of the
negative wave reflected from a short reservoir's back wall, and the 1/7
power-law velocity profile.
"""

import math

import numpy as np

# scripts/plot_run.py, beside this package: scripts/ is on the path wherever
# the package is importable (scripts/validate, python3 -m validation.X)
import plot_run

G = plot_run.G_DEFAULT
stoker_states = plot_run.stoker_states          # (h2, u2, U); Ritter for h0 = 0
stoker_profile = plot_run.stoker_profile        # (h, u) at (x, t)
chanson_profile = plot_run.chanson_profile      # friction front depth at (x, t)
chanson_front = plot_run.chanson_front          # friction front position x_s(t)
ideal_arrival_time = plot_run.ideal_arrival_time


def c0_of(d0, g=G):
    return math.sqrt(g * d0)


def montes_celerity(d0, h0, g=G):
    """Seed eq. (12), Montes (1998) as given by Chanson (2004): wet bed only (0 < h0 < d0)."""
    r = h0 / d0
    p = r ** 0.65167
    return math.sqrt(g * h0) * (0.63545 + 0.3286 * p) / (0.00251 + p)


def celerity_eq11(h2, h0, g=G):
    """Seed eq. (11): U/sqrt(g h0) = sqrt(((2 h2/h0 + 1)^2 - 1)/8)."""
    return math.sqrt(g * h0) * math.sqrt(((2.0 * h2 / h0 + 1.0) ** 2 - 1.0) / 8.0)


def arrival(x, d0, h0, threshold, g=G):
    """First time the Ritter/Stoker depth at x exceeds h0 + threshold (the seed's gauge definition)."""
    return ideal_arrival_time(x, d0, h0, threshold, g)


def celerity_eq10(x, x_ref, t, t_ref):
    """Seed eq. (10): U = dx/dt between a gauge and the reference gauge (x = 2.0 m)."""
    if t is None or t_ref is None or not (t > t_ref):
        return None
    return (x - x_ref) / (t - t_ref)


def chanson_arrival(x, d0, f, threshold, g=G, t_max=60.0):
    """First time the Whitham/Chanson friction solution exceeds `threshold` at x (bisection)."""
    def depth(t):
        return float(chanson_profile(x, t, d0, f, g))

    # March until the depth passes the threshold, then bisect.
    t_lo, t = 0.0, max(x / (2.0 * c0_of(d0, g)), 1e-3)
    while depth(t) <= threshold:
        t_lo, t = t, t * 1.05
        if t > t_max:
            return math.inf
    t_hi = t
    for _ in range(60):
        mid = 0.5 * (t_lo + t_hi)
        if depth(mid) > threshold:
            t_hi = mid
        else:
            t_lo = mid
    return 0.5 * (t_lo + t_hi)


def reflected_wave_position(t, d0, h0, reservoir, g=G, dt=1e-3):
    """x of the head of the negative wave reflected from the back wall at x = -L, or -L before.

    The head of the reflection travels on the C+ characteristic dx/dt = u + c
    of the undisturbed Ritter/Stoker solution, from (-L, L/c0). Behind it
    (x below this) the short reservoir has changed the flow.
    """
    c0 = c0_of(d0, g)
    t_wall = reservoir / c0
    x = -reservoir
    if t <= t_wall:
        return x
    s = t_wall
    while s < t:
        step = min(dt * max(s, 1.0), t - s)
        h, u = stoker_profile(x, s, d0, h0, g)
        x += step * (float(u) + math.sqrt(g * float(h)))
        s += step
    return x


def power_law_profile(z, depth, mean_velocity, exponent=1.0 / 7.0):
    """u(z) = (1 + n) U_mean (z/h)^n for 0 <= z <= h: the 1/7 law with the given depth mean."""
    z = np.asarray(z, float)
    return np.where((z >= 0) & (z <= depth),
                    (1.0 + exponent) * mean_velocity * np.clip(z / depth, 0.0, 1.0) ** exponent,
                    np.nan)


def equivalent_friction(d0, x1, x2, t1, t2, threshold, g=G):
    """Darcy f for which the Whitham/Chanson front has the mean celerity (x2 - x1)/(t2 - t1).

    The friction front's eq. (10) celerity falls monotonically with f, so
    bisect on log f in [1e-4, 1]. None if the celerity is above the
    frictionless value (f < 1e-4) or below f = 1.
    """
    target = (x2 - x1) / (t2 - t1)

    def celerity(f):
        return (x2 - x1) / (chanson_arrival(x2, d0, f, threshold, g) - chanson_arrival(x1, d0, f, threshold, g))

    lo, hi = math.log(1e-4), math.log(1.0)
    if celerity(math.exp(lo)) < target or celerity(math.exp(hi)) > target:
        return None
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        if celerity(math.exp(mid)) > target:
            lo = mid
        else:
            hi = mid
    return math.exp(0.5 * (lo + hi))


# --- the log-law wall (Python twins of sph/wall_law.h, docs/theory.md "Wall model")
KAPPA = 0.40  # sph/wall_law.h: Nikuradse's constants with y0 = nu/(9 u_tau) + k_s/30


def wall_law_friction_factor(U, h, ks, nu=1e-6):
    """Darcy f = 8 (u_tau/U)^2 of a wide uniform layer of depth h whose profile follows the
    wall law (depth mean (1/kappa)(ln(h/y0) - 1 + y0/h), y0 = nu/(9 u_tau) + k_s/30)."""
    s = U / 25.0
    for _ in range(500):
        y0 = nu / (9 * s) + ks / 30
        s = U / ((math.log(h / y0) - 1 + y0 / h) / KAPPA)
    return 8 * (s / U) ** 2


def colebrook_friction_factor(U, R, ks, nu=1e-6):
    """Colebrook-White, open-channel form: 1/sqrt(f) = -2 log10(k_s/(12 R) + 2.5/(Re sqrt(f))),
    Re = 4 R U / nu."""
    Re, x = 4 * R * U / nu, 8.0
    for _ in range(500):
        x = -2 * math.log10(ks / (12 * R) + 2.5 * x / Re)
    return 1 / x ** 2
