#!/usr/bin/python3
"""Fit a causal absorption filter G(s~)/sqrt(g/h) = N(s~)/D(s~), N(0) = D(0) = 1, deg N = deg D = order
(2 to 6; s~ = s sqrt(h/g)), to the ideal gain omega/(c0 + i c_e) (gauge at the paddle, 400 evanescent
modes) over kh in [0.05, 2] (--kh-min, --kh-max change the band).

Objective: the largest |R| on the band (120 points, whatever its width; docs/wavemaker.md section 2's
re-reflection formula).
Constraints, as penalties, that keep the filter usable in a loop with a noisy fluid:
  - passivity: Re G >= 0 on Omega in [1e-3, 1e3] (a filter with Re G < 0 somewhere puts energy into
    waves of that frequency: |R| > 1 there, and SPH noise has every frequency);
  - every pole pair with damping ratio >= 0.6, no pole faster than Omega = 10;
  - a high-frequency gain G(inf) <= 2 sqrt(g/h).
D is built from stable factors (pole pairs (w, zeta) and, for odd orders, a real pole), so it is
Hurwitz by construction. Optimiser: scipy's differential evolution (fixed seeds, so the result is
reproducible) polished by Nelder-Mead.

Prints the coefficients wavemaker/absorption_filter.cpp uses, max |R| for kh <= 1.5 and kh <= 2 (on
kh in [0.05, 2] whatever the fitted band), max |R| on the fitted band when it is not that one, and the
filter's poles, smallest Re G and largest |G|.
Run: /usr/bin/python3 scripts/fit_rational_absorption.py --order 4   (a few minutes per seed)
"""
import argparse

import numpy as np
from scipy.optimize import differential_evolution, minimize


def evanescent_sum(Om2, modes=400):
    """c_e = sum_n 4 sin^2(u_n)/(sin 2u_n + 2u_n), u_n = k_n h, with Omega^2 = -u_n tan(u_n)."""
    n = np.arange(1, modes + 1)
    lo, hi = np.zeros(modes), np.full(modes, np.pi / 2)
    for _ in range(100):  # bisection for eps = n pi - u in (0, pi/2): (n pi - eps) tan(eps) = Omega^2
        eps = 0.5 * (lo + hi)
        above = (n * np.pi - eps) * np.tan(eps) > Om2
        hi, lo = np.where(above, eps, hi), np.where(above, lo, eps)
    u = n * np.pi - 0.5 * (lo + hi)
    return np.sum(4 * np.sin(u) ** 2 / (np.sin(2 * u) + 2 * u))


def band(kh_min, kh_max, points=120):
    """(kh, Omega, c0, c_e) on kh_min..kh_max; Omega = omega sqrt(h/g)."""
    kh = np.linspace(kh_min, kh_max, points)
    om = np.sqrt(kh * np.tanh(kh))
    c0 = 4 * np.sinh(kh) ** 2 / (np.sinh(2 * kh) + 2 * kh)
    ce = np.array([evanescent_sum(o * o) for o in om])
    return kh, om, c0, ce


KH_MIN, KH_MAX = 0.05, 2.0  # the default band, also the one max |R| is always reported on
REFERENCE = band(KH_MIN, KH_MAX)
OM_WIDE = np.logspace(-3, 3, 600)
MIN_ZETA, MAX_POLE, MAX_HIGH_GAIN = 0.6, 10.0, 2.0


def polynomials(x, order):
    """x = [log w, zeta] per pole pair, [log p] for a real pole, then N's coefficients 1..order."""
    D, i = np.array([1.0]), 0
    for _ in range(order // 2):
        w, z = np.exp(x[i]), x[i + 1]
        D = np.convolve(D, [1.0, 2 * z / w, 1 / w ** 2])
        i += 2
    if order % 2:
        D = np.convolve(D, [1.0, 1 / np.exp(x[i])])
        i += 1
    N = np.concatenate([[1.0], x[i:i + order]])
    return N, D


def gain(N, D, s):
    return np.polyval(N[::-1], s) / np.polyval(D[::-1], s)


def reflection(N, D, on=REFERENCE):
    _, om, c0, ce = on
    G = gain(N, D, 1j * om)
    return np.abs((om - G * (c0 + 1j * ce)) / (om + G * (c0 - 1j * ce)))


def objective(x, order, on):
    N, D = polynomials(x, order)
    penalty, i = 0.0, 0
    for _ in range(order // 2):
        w, z = np.exp(x[i]), x[i + 1]
        penalty += 10 * max(0.0, MIN_ZETA - z) + 10 * max(0.0, w - MAX_POLE)
        i += 2
    if order % 2:
        penalty += 10 * max(0.0, np.exp(x[i]) - MAX_POLE)
    penalty += 10 * max(0.0, abs(N[-1] / D[-1]) - MAX_HIGH_GAIN)
    penalty += 10 * max(0.0, -gain(N, D, 1j * OM_WIDE).real.min())
    return reflection(N, D, on).max() + penalty


def fit(order, seeds, on=REFERENCE):
    bounds = []
    for _ in range(order // 2):
        bounds += [(np.log(0.3), np.log(MAX_POLE)), (MIN_ZETA, 1.5)]
    if order % 2:
        bounds += [(np.log(0.3), np.log(MAX_POLE))]
    bounds += [(-5.0, 5.0)] * order
    best = None
    for seed in seeds:
        r = differential_evolution(objective, bounds, args=(order, on), seed=seed, maxiter=3000, popsize=30,
                                   tol=1e-10, polish=False)
        r = minimize(objective, r.x, args=(order, on), method="Nelder-Mead",
                     options=dict(maxiter=40000, xatol=1e-10, fatol=1e-12))
        print(f"seed {seed}: objective {r.fun:.6f}", flush=True)
        if best is None or r.fun < best.fun:
            best = r
    return polynomials(best.x, order)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--order", type=int, default=4, choices=[2, 3, 4, 5, 6])
    parser.add_argument("--seeds", type=int, default=4, help="differential-evolution seeds 0..N-1 (best kept)")
    parser.add_argument("--kh-min", type=float, default=KH_MIN,
                        help="lower end of the kh band whose max |R| is minimised (120 points on the band; "
                             "the constraints do not depend on it)")
    parser.add_argument("--kh-max", type=float, default=KH_MAX, help="upper end of that band")
    args = parser.parse_args()
    if not 0 < args.kh_min < args.kh_max:
        parser.error("need 0 < --kh-min < --kh-max")
    fitted = band(args.kh_min, args.kh_max)
    N, D = fit(args.order, range(args.seeds), fitted)
    R, KH = reflection(N, D), REFERENCE[0]
    G = gain(N, D, 1j * OM_WIDE)
    poles = np.roots(D[::-1])
    print(f"order {args.order}")
    print("numerator   (ascending):", ", ".join(f"{c:.5f}" for c in N))
    print("denominator (ascending):", ", ".join(f"{c:.5f}" for c in D))
    print(f"max |R| kh <= 1.5: {R[KH <= 1.5].max():.4f}   kh <= 2: {R.max():.4f}")
    if (args.kh_min, args.kh_max) != (KH_MIN, KH_MAX):
        print(f"max |R| on the fitted band kh {args.kh_min:g}..{args.kh_max:g}: "
              f"{reflection(N, D, fitted).max():.4f}")
    print("poles:", ", ".join(f"{p:.4f}" for p in poles), " damping:", ", ".join(f"{-p.real / abs(p):.3f}" for p in poles))
    print(f"smallest Re G/K {G.real.min():.5f}, largest |G|/K {np.abs(G).max():.4f}, G(inf)/K {N[-1] / D[-1]:.4f}")
    g1 = reflection(np.array([1.0, 0.80904]), np.array([1.0, 1.06448]))  # docs/theory.md's G1, for comparison
    print(f"G1 max |R| kh <= 1.5: {g1[KH <= 1.5].max():.4f}   kh <= 2: {g1.max():.4f}")


if __name__ == "__main__":
    main()
