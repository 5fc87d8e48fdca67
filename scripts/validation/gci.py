"""Observed order of convergence and grid-convergence index (Roache 1994, 1998), in the
three-grid form with non-constant refinement ratios of Celik, Ghia, Roache, Freitas,
Coleman & Raad (2008), "Procedure for estimation and reporting of uncertainty due to
discretization in CFD applications", J. Fluids Eng. 130, 078001.

Three solutions phi1 (finest spacing h1) < phi2 (h2) < phi3 (coarsest h3):

    r21 = h2/h1, r32 = h3/h2, e21 = phi2 - phi1, e32 = phi3 - phi2, s = sign(e32/e21)
    p = (ln|e32/e21| + q(p)) / ln r21,  q(p) = ln((r21^p - s)/(r32^p - s))   (fixed point)
    phi_ext = (r21^p phi1 - phi2)/(r21^p - 1)
    GCI_fine = Fs |(phi1 - phi2)/phi1| / (r21^p - 1),  Fs = 1.25

s < 0 is oscillatory convergence (the GCI is then only indicative); e21 = 0 or no fixed
point means the order cannot be observed.
"""

import math

SAFETY = 1.25


def observed_order(h, phi, iterations=200, tol=1e-10):
    """(p, status) for three (spacing, value) pairs in any order; status is 'monotone',
    'oscillatory' or why no order exists ('flat', 'no convergence')."""
    pts = sorted(zip(h, phi))
    (h1, f1), (h2, f2), (h3, f3) = pts
    r21, r32 = h2 / h1, h3 / h2
    e21, e32 = f2 - f1, f3 - f2
    if e21 == 0.0 or e32 == 0.0:
        return None, "flat"
    ratio = e32 / e21
    s = 1.0 if ratio > 0 else -1.0
    p = math.log(abs(ratio)) / math.log(r21)
    if p <= 0.0:
        return None, "diverging"  # the change between grids grows as they are refined
    for _ in range(iterations):
        a, b = r21 ** p - s, r32 ** p - s
        if a <= 0.0 or b <= 0.0:
            return None, "no convergence"
        p_new = (math.log(abs(ratio)) + math.log(a / b)) / math.log(r21)
        if p_new <= 0.0:
            return None, "diverging"
        if abs(p_new - p) < tol:
            p = p_new
            break
        p = p_new
    else:
        return None, "no convergence"
    return p, ("monotone" if s > 0 else "oscillatory")


def gci(h, phi):
    """Dict with p, status, phi_ext, e_a (relative change fine-medium), gci (relative,
    fine grid), band (absolute half-width gci*|phi1|) and phi1; p is None when no order."""
    pts = sorted(zip(h, phi))
    (h1, f1), (h2, f2), _ = pts
    p, status = observed_order(h, phi)
    out = dict(p=p, status=status, phi1=f1, h1=h1, phi_ext=None, e_a=None, gci=None, band=None)
    if p is None or f1 == 0.0:
        return out
    r21 = h2 / h1
    out["phi_ext"] = (r21 ** p * f1 - f2) / (r21 ** p - 1.0)
    out["e_a"] = abs((f1 - f2) / f1)
    out["gci"] = SAFETY * out["e_a"] / (r21 ** p - 1.0)
    out["band"] = out["gci"] * abs(f1)
    return out


def error_order(h, err):
    """Least-squares slope of log(err) against log(h): the observed order of an error norm
    measured against an exact solution (any number of spacings >= 2)."""
    pts = [(math.log(a), math.log(b)) for a, b in zip(h, err) if a > 0 and b is not None and b > 0]
    if len(pts) < 2:
        return None
    n = len(pts)
    mx = sum(x for x, _ in pts) / n
    my = sum(y for _, y in pts) / n
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    if sxx == 0.0:
        return None
    return sum((x - mx) * (y - my) for x, y in pts) / sxx
