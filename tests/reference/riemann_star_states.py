#!/usr/bin/python3
"""Independent check of the exact Riemann solver's star states for Sod and the paper's
examples (tests/test_exact_riemann.cpp holds the values as regressions).

A different route from the C++ solver: the linear Mie-Grueneisen Hugoniot in closed form as a
function of density, p_H(rho) = [c0^2 (rho - rho0) + (g-1) rho (e_K + p_K (tau_K - tau)/2)]
/ [1 - (g-1) rho (tau_K - tau)/2], the isentrope integrated in rho with fixed-step RK4
(1e5 steps), and the star condition solved by bisection on the wave curves' parameter.
Run: /usr/bin/python3 tests/reference/riemann_star_states.py
"""
import math


def eos(c0, g, rho0):
    p = lambda rho, e: c0 * c0 * (rho - rho0) + (g - 1) * rho * e
    c2 = lambda rho, e: c0 * c0 + (g - 1) * (e + p(rho, e) / rho)
    return p, c2


def shock_curve(c0, g, rho0, rhoK, eK):
    p, _ = eos(c0, g, rho0)
    pK = p(rhoK, eK)
    tK = 1 / rhoK

    def at(rho):  # post-shock pressure and |u jump| at density rho > rhoK
        t = 1 / rho
        ph = (c0 * c0 * (rho - rho0) + (g - 1) * rho * (eK + pK * (tK - t) / 2)) / (
            1 - (g - 1) * rho * (tK - t) / 2)
        return ph, math.sqrt(max(ph - pK, 0) * (tK - t))

    return at


def rarefaction_curve(c0, g, rho0, rhoK, eK, rho_end, n=100000):
    """Tabulates (p, w) from rhoK down to rho_end along the isentrope, RK4 in rho."""
    p, c2 = eos(c0, g, rho0)
    f = lambda rho, y: (p(rho, y[0]) / rho ** 2, math.sqrt(max(c2(rho, y[0]), 0)) / rho)
    h = (rho_end - rhoK) / n
    rho, y = rhoK, (eK, 0.0)
    table = [(p(rho, y[0]), 0.0, rho)]
    for _ in range(n):
        k1 = f(rho, y)
        k2 = f(rho + h / 2, (y[0] + h / 2 * k1[0], y[1] + h / 2 * k1[1]))
        k3 = f(rho + h / 2, (y[0] + h / 2 * k2[0], y[1] + h / 2 * k2[1]))
        k4 = f(rho + h, (y[0] + h * k3[0], y[1] + h * k3[1]))
        y = (y[0] + h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]),
             y[1] + h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]))
        rho += h
        table.append((p(rho, y[0]), -y[1], rho))  # w = integral c/rho drho (h < 0)
    return table


def solve(left, right):
    """left/right: (c0, g, rho0, rho, e, u). Shock on the left side, rarefaction on the right
    (or both rarefactions, symmetric): returns p*, u*, rho*_L, rho*_R."""
    cL, gL, r0L, rL, eL, uL = left
    cR, gR, r0R, rR, eR, uR = right
    pR = eos(cR, gR, r0R)[0](rR, eR)
    table = rarefaction_curve(cR, gR, r0R, rR, eR, 0.05 * rR, 400000)
    shock = shock_curve(cL, gL, r0L, rL, eL)

    def right_at(ps):  # interpolate the right rarefaction at pressure ps
        for (p0, w0, q0), (p1, w1, q1) in zip(table, table[1:]):
            if p1 <= ps <= p0:
                s = (ps - p0) / (p1 - p0)
                return w0 + s * (w1 - w0), q0 + s * (q1 - q0)
        raise ValueError("pressure outside the table")

    lo, hi = rL * (1 + 1e-12), rL * (gL + 1) / (gL - 1) * (1 - 1e-9)  # below max compression
    for _ in range(200):  # bisection on the shocked left density
        mid = 0.5 * (lo + hi)
        ps, jump = shock(mid)
        if ps >= pR:
            hi = mid
            continue
        w, _ = right_at(ps)
        if (uL - jump) - (uR - w) > 0:
            lo = mid
        else:
            hi = mid
    ps, jump = shock(mid)
    w, rhoR = right_at(ps)
    return ps, uL - jump, mid, rhoR


if __name__ == "__main__":
    # (c0, g, rho0, rho, e, u); e from the scenes' p via the EOS.
    cases = {
        "ex4 (literal)": ((1290.0, 5.0, 15750.0, 15750.0, 1.0e6 / (4 * 15750.0), 0.0),
                          (6520.0, 3.0, 2470.0, 2470.0, 3.5e10 / (2 * 2470.0), 0.0)),
        "ex4-ideal": ((1290.0, 5.0, 15750.0, 15750.0, 1.0e6 / (4 * 15750.0), 0.0),
                      (0.0, 3.0, 2470.0, 2470.0, 3.5e10 / (2 * 2470.0), 0.0)),
        "ex5 (literal)": ((760.0, 1.4, 1.575, 1.575, 0.0, 0.0),
                          (2520.0, 5.0, 15750.0, 15750.0, 2.0e10 / (4 * 15750.0), 0.0)),
        "ex5-ideal": ((760.0, 1.4, 1.575, 1.575, 0.0, 0.0),
                      (0.0, 5.0, 15750.0, 15750.0, 2.0e10 / (4 * 15750.0), 0.0)),
        "sod": ((0.0, 1.4, 1.0, 0.125, 0.1 / (0.4 * 0.125), 0.0),
                (0.0, 1.4, 1.0, 1.0, 1.0 / 0.4, 0.0)),  # mirrored: shock side first
    }
    for name, (a, b) in cases.items():
        ps, us, ra, rb = solve(a, b)
        print(f"{name:14s} p* = {ps:.9e}  u* = {us:+.9e}  rho*(shocked) = {ra:.9e}  "
              f"rho*(expanded) = {rb:.9e}")
