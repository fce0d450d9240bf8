#!/usr/bin/python3
"""Fit a causal absorption filter G(s~)/sqrt(g/h) = N(s~)/D(s~), N(0) = D(0) = 1, deg N = deg D = order
(2 to 6; s~ = s sqrt(h/g)), to the ideal gain omega/(c0 + i c_e) (gauge at the paddle, 400 evanescent
modes) over kh in [0.05, 2] (--kh-min, --kh-max change the band).

Objective: the largest |R| on the band (120 points, whatever its width; docs/wavemaker.md section 2's
re-reflection formula).
Constraints, as penalties, that keep the filter usable in a loop with a noisy fluid:
  - passivity: Re G >= 0 (or --min-real-gain) on Omega in [1e-3, 1e3] (a filter with Re G < 0 somewhere puts energy into
    waves of that frequency: |R| > 1 there, and SPH noise has every frequency);
  - every pole pair with damping ratio >= 0.6, no pole faster than Omega = 10 (--min-damping,
    --max-pole);
  - a high-frequency gain G(inf) <= 2 sqrt(g/h) (--max-high-gain).
With the gauge at a distance (--gauge-per-depth x_g/h > 0) the objective is the re-reflection for a
gauge there, R = 1 - 2 (G c0/Omega) cos(k x_g)/[1 + (G/Omega)(c0 e^{-i k x_g} - i E(x_g))], and
passivity becomes |R| <= 1 + --overshoot on kh in [1e-3, 1e3] (at x_g = 0 the two are the same).
D is built from stable factors (pole pairs (w, zeta) and, for odd orders, a real pole), so it is
Hurwitz by construction. Optimiser: scipy's differential evolution (fixed seeds, so the result is
reproducible) polished by Nelder-Mead.

Prints the coefficients wavemaker/absorption_filter.cpp uses (and at full precision), max |R| for
kh <= 1.5 and kh <= 2 (on kh in [0.05, 2] whatever the fitted band), max |R| on the fitted band when
it is not that one, and the filter's poles, smallest Re G and largest |G|.
Run: /usr/bin/python3 scripts/fit_rational_absorption.py --order 4   (a few minutes per seed)
"""
import argparse

import numpy as np
from scipy.optimize import differential_evolution, minimize


def evanescent_sum(Om2, modes=400, x_per_depth=0.0):
    """c_e = sum_n 4 sin^2(u_n)/(sin 2u_n + 2u_n), u_n = k_n h, with Omega^2 = -u_n tan(u_n); at a distance
    x from the paddle each term decays as exp(-u_n x/h) (E(x_g))."""
    n = np.arange(1, modes + 1)
    lo, hi = np.zeros(modes), np.full(modes, np.pi / 2)
    for _ in range(100):  # bisection for eps = n pi - u in (0, pi/2): (n pi - eps) tan(eps) = Omega^2
        eps = 0.5 * (lo + hi)
        above = (n * np.pi - eps) * np.tan(eps) > Om2
        hi, lo = np.where(above, eps, hi), np.where(above, lo, eps)
    u = n * np.pi - 0.5 * (lo + hi)
    return np.sum(4 * np.sin(u) ** 2 / (np.sin(2 * u) + 2 * u) * np.exp(-u * x_per_depth))


def band(kh_min, kh_max, points=120, x_per_depth=0.0, kh=None):
    """(kh, Omega, c0, c_e at x_g, x_g/h) on kh_min..kh_max (or the given kh); Omega = omega sqrt(h/g)."""
    if kh is None:
        kh = np.linspace(kh_min, kh_max, points)
    om = np.sqrt(kh * np.tanh(kh))
    c0 = 4 * np.sinh(kh) ** 2 / (np.sinh(2 * kh) + 2 * kh) if kh.max() < 300 else \
        2 * np.tanh(kh) / (1 + np.where(kh < 300, 2 * kh / np.sinh(np.minimum(2 * kh, 600)), 0.0))
    ce = np.array([evanescent_sum(o * o, x_per_depth=x_per_depth) for o in om])
    return kh, om, c0, ce, x_per_depth


KH_MIN, KH_MAX = 0.05, 2.0  # the default band, also the one max |R| is always reported on
REFERENCE = band(KH_MIN, KH_MAX)
OM_WIDE = np.logspace(-3, 3, 600)
KH_WIDE = np.logspace(-3, 3, 500)  # where |R| <= 1 + overshoot is asked for a gauge at a distance


class Limits:
    """The constraints' limits (module defaults: the shipped fits')."""
    min_damping, max_pole, max_high_gain, overshoot, min_real_gain = 0.6, 10.0, 2.0, 0.0, 0.0
    wide = None  # band() on KH_WIDE for a gauge at a distance, else None (passivity as Re G >= 0)


LIMITS = Limits()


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
    kh, om, c0, ce, xh = on
    G = gain(N, D, 1j * om)
    if xh == 0.0:
        return np.abs((om - G * (c0 + 1j * ce)) / (om + G * (c0 - 1j * ce)))
    return np.abs(1 - 2 * (G * c0 / om) * np.cos(kh * xh) / (1 + (G / om) * (c0 * np.exp(-1j * kh * xh) - 1j * ce)))


def objective(x, order, on):
    N, D = polynomials(x, order)
    penalty, i = 0.0, 0
    for _ in range(order // 2):
        w, z = np.exp(x[i]), x[i + 1]
        penalty += 10 * max(0.0, LIMITS.min_damping - z) + 10 * max(0.0, w - LIMITS.max_pole)
        i += 2
    if order % 2:
        penalty += 10 * max(0.0, np.exp(x[i]) - LIMITS.max_pole)
    penalty += 10 * max(0.0, abs(N[-1] / D[-1]) - LIMITS.max_high_gain)
    if LIMITS.wide is None:
        penalty += 10 * max(0.0, LIMITS.min_real_gain - gain(N, D, 1j * OM_WIDE).real.min())
    else:
        penalty += 10 * max(0.0, reflection(N, D, LIMITS.wide).max() - 1.0 - LIMITS.overshoot)
    return reflection(N, D, on).max() + penalty


def fit(order, seeds, on=REFERENCE):
    bounds = []
    for _ in range(order // 2):
        bounds += [(np.log(0.3), np.log(LIMITS.max_pole)), (LIMITS.min_damping, 1.5)]
    if order % 2:
        bounds += [(np.log(0.3), np.log(LIMITS.max_pole))]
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
    parser.add_argument("--first-seed", type=int, default=0, help="start the seeds there instead of 0")
    parser.add_argument("--gauge-per-depth", type=float, default=0.0,
                        help="x_g/h of the gauge the filter is fitted for (default 0: at the paddle)")
    parser.add_argument("--min-damping", type=float, default=Limits.min_damping, help="pole pairs' damping ratio")
    parser.add_argument("--max-pole", type=float, default=Limits.max_pole, help="largest pole |Omega|")
    parser.add_argument("--max-high-gain", type=float, default=Limits.max_high_gain, help="largest |G(inf)|/sqrt(g/h)")
    parser.add_argument("--min-real-gain", type=float, default=0.0,
                        help="passivity with a margin: Re G/sqrt(g/h) >= this (gauge at the paddle)")
    parser.add_argument("--overshoot", type=float, default=0.0,
                        help="with --gauge-per-depth > 0: |R| <= 1 + this on kh 1e-3..1e3")
    parser.add_argument("--kh-min", type=float, default=KH_MIN,
                        help="lower end of the kh band whose max |R| is minimised (120 points on the band; "
                             "the constraints do not depend on it)")
    parser.add_argument("--kh-max", type=float, default=KH_MAX, help="upper end of that band")
    args = parser.parse_args()
    if not 0 < args.kh_min < args.kh_max:
        parser.error("need 0 < --kh-min < --kh-max")
    if not 0 <= args.gauge_per_depth < 1:
        parser.error("need 0 <= --gauge-per-depth < 1")
    LIMITS.min_damping, LIMITS.max_pole = args.min_damping, args.max_pole
    LIMITS.max_high_gain, LIMITS.overshoot = args.max_high_gain, args.overshoot
    LIMITS.min_real_gain = args.min_real_gain
    xh = args.gauge_per_depth
    reference = band(KH_MIN, KH_MAX, x_per_depth=xh)
    if xh > 0:
        LIMITS.wide = band(0, 0, x_per_depth=xh, kh=KH_WIDE)
    fitted = band(args.kh_min, args.kh_max, x_per_depth=xh)
    N, D = fit(args.order, range(args.first_seed, args.first_seed + args.seeds), fitted)
    R, KH = reflection(N, D, reference), REFERENCE[0]
    G = gain(N, D, 1j * OM_WIDE)
    poles = np.roots(D[::-1])
    print(f"order {args.order}")
    print("numerator   (ascending):", ", ".join(f"{c:.5f}" for c in N))
    print("denominator (ascending):", ", ".join(f"{c:.5f}" for c in D))
    print("numerator   (full):", ", ".join(repr(float(c)) for c in N))
    print("denominator (full):", ", ".join(repr(float(c)) for c in D))
    if xh > 0:
        print(f"gauge at x_g/h = {xh:g}: largest |R| on kh 1e-3..1e3 {reflection(N, D, LIMITS.wide).max():.4f}")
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
