#!/usr/bin/env python3
"""How far the fluid's density has drifted from the spacing of its particles, from a run's snapshots.

The solver's density rho_c evolves by the continuity equation (plus delta-SPH); the kernel sum of the
positions, rho_k = sum_b m_b W_ab (fluid and boundary particles, self included), is what the spacing
says. Where rho_k / rho_c rises, the particles are packed closer than their density says and the
fluid's volume by the positions shrinks at an unchanged sum of m/rho (docs/physics.md, Adami walls,
"Level under waves").

  density_drift.py bands  RUN --kernel wendland_c2 --h-coef 1.6 SNAPSHOT ...
      rho_k / rho_c and rho_c, mean per depth band over x in [--x-min, --x-max], per snapshot index.
  density_drift.py budget RUN --kernel wendland_c2 --h-coef 1.6 --c0 17.858 --delta 0.1 K0 K1
      follows the particles of the floor band (z < 2h) and of the bulk (--bulk) chosen at snapshot K0
      by id to K1, and checks d(rho_k - rho_c)/dt = M - D: M the boundary particles' share of the
      continuity sum, sum_w m_w (u_w - v_w) . grad_a W_aw with u_w their stored (imposed) velocity and
      v_w the wall's own (0 for fixed walls; paddles are not told apart, so keep them out of the x
      range), D delta-SPH's term with the hydrostatic correction in its pressure form
      (sph/physics/delta_sph.hpp). M and D are integrated by the trapezoid over the snapshots, which
      must be dense (a few per wave period at least).

Kernels: wendland_c2 and quadratic (h = h_coef sqrt(2) d0, d0 from the fluid particles' mass and
--rho0). Reads RUN/snapshots/particles_NNNNNN.h5 (docs/outputs.md).

  density_drift.py --self-check
      each kernel integrates to 1 and F is its derivative (on a fine lattice and by central
      differences), and `bands` reads back the ratio of a synthetic snapshot whose densities are the
      kernel sum divided by 1.02.
"""

import argparse
import math
import sys

import numpy as np


def kernel_of(name, h):
    """W(r) and F(r) with grad_a W_ab = F (r_a - r_b), 2D, support 2h."""
    if name == "wendland_c2":
        a = 7.0 / (4.0 * math.pi * h * h)
        return (lambda q: a * (1 - q / 2) ** 4 * (2 * q + 1),
                lambda q: -5.0 * a * (1 - q / 2) ** 3 / (h * h))
    if name == "quadratic":
        a = 3.0 / (2.0 * math.pi * h * h)
        return (lambda q: a * (q * q / 4 - q + 1),
                lambda q: a / (h * h) * (0.5 - 1.0 / np.maximum(q, 1e-12)))
    sys.exit(f"density_drift.py: --kernel {name}: expected wendland_c2 or quadratic")


def load(run, k):
    import h5py
    path = f"{run}/snapshots/particles_{k:06d}.h5"
    try:
        f = h5py.File(path, "r")
    except OSError as e:
        sys.exit(f"density_drift.py: {path}: {e}")
    with f:
        return {"t": float(f.attrs["time_s"]), "role": f["role"][:], "x": f["geometry"][:],
                "rho": f["density"][:], "m": f["mass"][:], "p": f["pressure"][:],
                "u": f["velocity"][:][:, :2], "id": f["id"][:]}


def smoothing_length(s, args):
    fluid = s["role"] == 0
    d0 = math.sqrt(float(np.median(s["m"][fluid])) / args.rho0)
    return args.h_coef * math.sqrt(2.0) * d0


def pair_sums(s, sel, h, W, F, args, budget):
    """Per particle of sel: rho_k, and with budget M and D."""
    from scipy.spatial import cKDTree
    X = s["x"]
    tree = cKDTree(X)
    out = np.zeros((len(sel), 3))
    coef = args.delta * h * args.c0 if budget else 0.0
    eta2 = 0.01 * h * h
    for i, (a, nb) in enumerate(zip(sel, tree.query_ball_point(X[sel], 2.0 * h))):
        nb = np.asarray(nb)
        rab = X[a] - X[nb]
        r2 = (rab ** 2).sum(1)
        q = np.sqrt(r2) / h
        out[i, 0] = (s["m"][nb] * W(q)).sum()
        if not budget:
            continue
        f = np.where(nb == a, 0.0, F(q))
        wall = s["role"][nb] != 0
        out[i, 1] = (s["m"][nb][wall] * f[wall] * (s["u"][nb][wall] * rab[wall]).sum(1)).sum()
        dab = (s["p"][nb] - s["p"][a] - 0.5 * args.g * (s["rho"][a] + s["rho"][nb]) * rab[:, 1]) / args.c0 ** 2
        out[i, 2] = (coef * -2.0 * dab * r2 * f * s["m"][nb] / (s["rho"][nb] * (r2 + eta2))).sum()
    return out


def bands(args):
    edges = args.bands
    print("t [s]  " + "  ".join(f"z {a:.3f}-{b:.3f}: rho_k/rho_c rho_c" for a, b in zip(edges[:-1], edges[1:])))
    for k in args.snapshots:
        s = load(args.run, k)
        h = smoothing_length(s, args)
        W, F = kernel_of(args.kernel, h)
        x, z = s["x"][:, 0], s["x"][:, 1]
        sel = np.where((s["role"] == 0) & (x > args.x_min) & (x < args.x_max) & (z < edges[-1]))[0]
        rk = pair_sums(s, sel, h, W, F, args, False)[:, 0]
        ratio, rc, zs = rk / s["rho"][sel], s["rho"][sel], z[sel]
        cells = []
        for a, b in zip(edges[:-1], edges[1:]):
            m = (zs >= a) & (zs < b)
            cells.append(f"{ratio[m].mean():.4f} {rc[m].mean():.2f}" if m.any() else "- -")
        print(f"{s['t']:7.2f}  " + "  ".join(cells))


def budget(args):
    if args.c0 is None or args.delta is None:
        sys.exit("density_drift.py budget: --c0 and --delta are required (delta-SPH's coefficient delta h c0)")
    s0 = load(args.run, args.k0)
    h = smoothing_length(s0, args)
    W, F = kernel_of(args.kernel, h)
    x, z = s0["x"][:, 0], s0["x"][:, 1]
    inside = (s0["role"] == 0) & (x > args.x_min) & (x < args.x_max)
    groups = {f"floor z < {2 * h:.3f} m": s0["id"][inside & (z < 2 * h)],
              f"bulk z {args.bulk[0]:.3f}-{args.bulk[1]:.3f} m": s0["id"][inside & (z >= args.bulk[0]) & (z < args.bulk[1])]}
    times, series = [], {g: [] for g in groups}
    for k in range(args.k0, args.k1 + 1):
        s = load(args.run, k)
        times.append(s["t"])
        where = np.empty(int(s["id"].max()) + 1, dtype=np.int64)
        where[s["id"]] = np.arange(len(s["id"]))
        for g, ids in groups.items():
            sel = where[ids]
            sums = pair_sums(s, sel, h, W, F, args, True)
            series[g].append([sums[:, 0].mean(), s["rho"][sel].mean(), sums[:, 1].mean(), sums[:, 2].mean()])
    t = np.array(times)
    trapezoid = getattr(np, "trapezoid", None) or np.trapz
    for g, rows in series.items():
        r = np.array(rows)
        gap = r[:, 0] - r[:, 1]
        im, idl = trapezoid(r[:, 2], t), trapezoid(r[:, 3], t)
        print(f"{g}: {len(groups[g])} particles, t = {t[0]:.3f}-{t[-1]:.3f} s: rho_k - rho_c changed "
              f"{gap[-1] - gap[0]:+.4f} kg/m^3; integral of M {im:+.4f}, of D {idl:+.4f}, M - D {im - idl:+.4f}; "
              f"unexplained {gap[-1] - gap[0] - (im - idl):+.4f}")


def self_check():
    import contextlib
    import io
    import os
    import tempfile
    import h5py
    failures = []
    h = 0.02
    for name in ("wendland_c2", "quadratic"):
        W, F = kernel_of(name, h)
        step = h / 50.0
        g = np.arange(-2 * h, 2 * h + step / 2, step)
        gx, gz = np.meshgrid(g, g)
        q = np.sqrt(gx ** 2 + gz ** 2) / h
        integral = (np.where(q < 2, W(np.minimum(q, 2)), 0.0)).sum() * step * step
        r = np.linspace(0.2 * h, 1.9 * h, 7)
        dwdr = (W((r + 1e-7) / h) - W((r - 1e-7) / h)) / 2e-7
        slope = np.max(np.abs(F(r / h) * r - dwdr) / np.max(np.abs(dwdr)))
        print(f"{name}: integral of W {integral:.6f}, largest |F r - dW/dr| {slope:.1e} of max |dW/dr|")
        if abs(integral - 1.0) > 2e-3 or slope > 1e-5:
            failures.append(name)
    # A lattice of fluid at d0 = 0.01 m, 1000 kg/m^3 d0^2 each, densities the kernel sum / 1.02.
    d0, hc = 0.01, 1.6
    xs, zs = np.meshgrid(np.arange(0.005, 1.0, d0), np.arange(0.005, 0.3, d0))
    X = np.c_[xs.ravel(), zs.ravel()]
    n = len(X)
    m = np.full(n, 1000.0 * d0 * d0)
    args = argparse.Namespace(run=None, kernel="wendland_c2", h_coef=hc, rho0=1000.0, g=9.81, c0=None, delta=None)
    snap = {"t": 0.0, "role": np.zeros(n, dtype=np.uint8), "x": X, "rho": np.ones(n), "m": m,
            "p": np.zeros(n), "u": np.zeros((n, 2)), "id": np.arange(n, dtype=np.uint32)}
    hh = smoothing_length(snap, args)
    Wk, Fk = kernel_of("wendland_c2", hh)
    rho = pair_sums(snap, np.arange(n), hh, Wk, Fk, args, False)[:, 0] / 1.02
    with tempfile.TemporaryDirectory() as tmp:
        os.makedirs(f"{tmp}/snapshots")
        with h5py.File(f"{tmp}/snapshots/particles_000000.h5", "w") as f:
            f.attrs["time_s"] = 0.0
            f["role"], f["geometry"], f["density"], f["mass"] = snap["role"], X, rho, m
            f["pressure"], f["velocity"], f["id"] = snap["p"], np.zeros((n, 3)), snap["id"]
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            bands(argparse.Namespace(run=tmp, kernel="wendland_c2", h_coef=hc, rho0=1000.0, x_min=0.2,
                                     x_max=0.8, bands=[0.1, 0.2], snapshots=[0]))
    ratio = float(out.getvalue().splitlines()[1].split()[1])
    print(f"bands on a lattice whose density is the kernel sum / 1.02: {ratio:.4f}")
    if abs(ratio - 1.02) > 1e-4:
        failures.append("bands")
    if failures:
        sys.exit(f"density_drift.py --self-check: FAILED {', '.join(failures)}")
    print("density_drift.py --self-check: passed")


def main():
    if sys.argv[1:] == ["--self-check"]:
        self_check()
        return
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="mode", required=True)
    for name in ("bands", "budget"):
        p = sub.add_parser(name)
        p.add_argument("run")
        p.add_argument("--kernel", required=True)
        p.add_argument("--h-coef", type=float, required=True)
        p.add_argument("--rho0", type=float, default=1000.0)
        p.add_argument("--g", type=float, default=9.81)
        p.add_argument("--x-min", type=float, default=-math.inf)
        p.add_argument("--x-max", type=float, default=math.inf)
        p.add_argument("--c0", type=float)
        p.add_argument("--delta", type=float)
        if name == "bands":
            p.add_argument("--bands", type=float, nargs="+", default=[0.0, 0.03, 0.06, 0.12, 0.18, 0.24, 0.28],
                           help="band edges in z [m]")
            p.add_argument("snapshots", type=int, nargs="+")
        else:
            p.add_argument("--bulk", type=float, nargs=2, default=[0.06, 0.24])
            p.add_argument("k0", type=int)
            p.add_argument("k1", type=int)
    args = ap.parse_args()
    bands(args) if args.mode == "bands" else budget(args)


if __name__ == "__main__":
    main()
