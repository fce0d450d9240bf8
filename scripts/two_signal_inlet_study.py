#!/usr/bin/python3
"""Study: an absorbing piston driven by two signals at a section x_s in front of it, the elevation eta and
the depth-integrated flux Q, measured like wavemaker::run_packet_absorption (a left-going Gaussian packet
in the modal linear flume, |R| = sqrt(E_out / E_in) once the re-reflected packet has left the paddle).
docs/studies/2026-12-24-two-signal-inlet.md reports what it gives and why it was made.

The absorber (linear theory, progressive waves at x_s; the piston's evanescent modes are negligible
there): the returning wave at x_s is eta_ret = (eta - Q / c(omega)) / 2 (a right-going wave has
Q = c eta, a left-going one Q = -c eta), it reaches the piston after the propagation e^{-i k x_s}, and a
piston radiates (H/S)(kh) U / omega of elevation for a velocity U (Biesel). So the velocity that cancels
the returning wave's reflection is
    U(omega) = -(omega / (2 H/S)) e^{-i k x_s} eta(x_s) + (k / (2 H/S)) e^{-i k x_s} Q(x_s),
two zero-phase factors times a propagation delay of at least x_s / sqrt(g h): the lead time that a
gauge on the paddle does not have. Each factor becomes a causal FIR filter at the communication step
dt: the response sampled on an FFT grid (with e^{i omega dt / 2} for the hold of U), tapered to zero
between kh_max and taper * kh_max, transformed to the time domain; the part at negative times is
dropped (its share of the kernel's norm is reported) and the kernel is cut at --taps-s seconds.

The modal flume is wavemaker/linear_flume.hpp's model, here in numpy: piston at x = 0, wall at x = l,
modes kappa_i = i pi / l, the exact zero-order-hold step, and the flux from continuity,
    Q(x) = U d (1 - x / l) - sum_i [(omega_i^2 / g) psi_i + beta_i U] sin(kappa_i x) / kappa_i.
--self-check tests that continuity (d eta/dt = -dQ/dx by finite differences on a random state), the
energy with the piston held (|R| = 1) and the linearity of the loop (a gain G on the filter gives
|R| = |1 - G|, since the absorber alone is nearly exact).

  /usr/bin/python3 scripts/two_signal_inlet_study.py --self-check
  /usr/bin/python3 scripts/two_signal_inlet_study.py --out DIR [--png docs/img/two_signal_inlet.png]
      [--compare DIR4/controller_measured.csv:"order-4 fit, gauge on the piston"]
"""
import argparse
import csv
import os

import numpy as np

G = 9.81


def wave_number(omega, d):
    """k of omega^2 = g k tanh(k d) by Newton (vectorised; omega > 0)."""
    k = np.maximum(omega**2 / G, omega / np.sqrt(G * d))
    for _ in range(60):
        kd = np.minimum(k * d, 350.0)
        k = k - (G * k * np.tanh(kd) - omega**2) / (G * np.tanh(kd) + G * k * d / np.cosh(kd) ** 2)
    return k


def h_over_s(kh):
    """Biesel's piston transfer 2 (cosh 2kh - 1) / (sinh 2kh + 2kh); kh for kh -> 0."""
    kh = np.minimum(kh, 300.0)
    small = kh < 1e-3
    khs = np.where(small, 1.0, kh)
    return np.where(small, kh, 2.0 * (np.cosh(2 * khs) - 1.0) / (np.sinh(2 * khs) + 2 * khs))


class ModalFlume:
    """wavemaker/linear_flume.hpp in numpy: eta_0' = (d/l) U, eta_i' = (omega_i^2/g) psi_i + beta_i U,
    psi_i' = -g eta_i, stepped exactly for a held U."""

    def __init__(self, depth_m, length_m, modes):
        self.d, self.l = depth_m, length_m
        self.kap = np.arange(1, modes + 1) * np.pi / length_m
        self.om = np.sqrt(G * self.kap * np.tanh(self.kap * depth_m))
        self.beta = 2 * np.tanh(self.kap * depth_m) / (self.kap * length_m)
        self.eta = np.zeros(modes)
        self.psi = np.zeros(modes)
        self.eta0 = 0.0

    def step(self, u, dt):
        w = self.om
        c, s = np.cos(w * dt), np.sin(w * dt)
        rate = (w**2 / G) * self.psi + self.beta * u
        eta = self.eta * c + rate / w * s
        self.psi = self.psi - G * (self.eta * s / w + rate * (1 - c) / w**2)
        self.eta = eta
        self.eta0 += self.d / self.l * u * dt

    def elevation(self, x):
        return self.eta0 + np.dot(self.eta, np.cos(self.kap * x))

    def elevation_rate(self, x, u):
        return self.d / self.l * u + np.dot((self.om**2 / G) * self.psi + self.beta * u, np.cos(self.kap * x))

    def flux(self, x, u):
        rate = (self.om**2 / G) * self.psi + self.beta * u
        return u * self.d * (1 - x / self.l) - np.dot(rate, np.sin(self.kap * x) / self.kap)

    def energy(self):
        return 0.5 * self.l * np.sum(0.5 * G * self.eta**2 + self.om**2 / (2 * G) * self.psi**2)


def design_filters(depth_m, x_s, dt, taps, kh_max, taper):
    """Causal FIR kernels (for eta and for Q) of the absorber at step dt; returns them and the share of
    each full kernel's norm that lies at negative times (dropped)."""
    n_fft = 1
    while n_fft < 8 * taps:
        n_fft *= 2
    om = 2 * np.pi * np.fft.rfftfreq(n_fft, dt)
    om[0] = 1e-9
    k = wave_number(om, depth_m)
    kh = k * depth_m
    delay = np.exp(-1j * np.minimum(k, 1e6) * x_s) * np.exp(1j * om * dt / 2)
    window = np.clip((taper * kh_max - kh) / ((taper - 1) * kh_max), 0.0, 1.0)
    window = 0.5 - 0.5 * np.cos(np.pi * window)   # 1 below kh_max, raised-cosine to 0 at taper kh_max
    hs = h_over_s(kh)
    kernels, shares = [], []
    for response in (-(om / (2 * hs)) * delay, (k / (2 * hs)) * delay):
        h = np.fft.irfft(response * window, n_fft)
        shares.append(float(np.sqrt(np.sum(h[n_fft // 2:] ** 2) / np.sum(h**2))))
        kernels.append(h[:taps])
    return kernels[0], kernels[1], shares


def packet(kh, depth_m, x_s, steps_per_period, modes_per_depth, taps_s, kh_max, taper, gain=1.0,
           sigma_wavelengths=2.0, amplitude_m=0.01, substeps=1, noise_m=0.0):
    """|R| of a left-going packet (carrier kh) absorbed by the two-signal piston, and the kernels'
    non-causal shares. The filter samples eta and Q every T / steps_per_period and holds U over that
    step; the flume takes `substeps` steps in it (as a fluid with a finer step of its own would).
    noise_m > 0 adds white noise of that rms to each eta sample and c0 times it to each Q sample (a
    gauge's noise); with amplitude_m = 0 the result is instead the noise's own effect: (rms elevation
    of the waves the inlet made, largest inlet excursion)."""
    d = depth_m
    k0 = kh / d
    omega0 = np.sqrt(G * k0 * np.tanh(kh))
    period = 2 * np.pi / omega0
    sigma = sigma_wavelengths * 2 * np.pi / k0
    margin = 3 * d + x_s
    half = 4.0 * sigma
    length = 2 * half + 2 * margin + sigma
    x0 = margin + half + 0.5 * sigma
    f = ModalFlume(d, length, int(np.ceil(modes_per_depth / d * length / np.pi)))
    # The packet's projection on cos(kappa_i x), as run_packet_absorption sets it.
    pref = (2.0 / length) * amplitude_m * np.sqrt(2 * np.pi) * sigma * 0.5
    fi = pref * (np.exp(1j * f.kap * x0) * np.exp(-((k0 + f.kap) ** 2) * sigma**2 / 2)
                 + np.exp(-1j * f.kap * x0) * np.exp(-((k0 - f.kap) ** 2) * sigma**2 / 2))
    f.eta = fi.real.copy()
    f.psi = -G * fi.imag / f.om
    e_in = f.energy()
    dt = period / steps_per_period
    taps = int(round(taps_s / dt))
    h_eta, h_q, shares = design_filters(d, x_s, dt, taps, kh_max, taper)
    h_eta, h_q = gain * h_eta, gain * h_q
    cg = omega0 / k0 * 0.5 * (1 + 2 * kh / np.sinh(2 * kh))
    cos_s, sin_s = np.cos(f.kap * x_s), np.sin(f.kap * x_s) / f.kap
    eta_hist, q_hist = np.zeros(taps), np.zeros(taps)
    u = 0.0
    rng = np.random.default_rng(7)
    c0 = np.sqrt(G * d)
    x_inlet, x_max = 0.0, 0.0
    for n in range(int(np.ceil(2 * x0 / cg / dt))):
        rate = (f.om**2 / G) * f.psi + f.beta * u
        eta_hist = np.roll(eta_hist, 1)
        q_hist = np.roll(q_hist, 1)
        eta_hist[0] = f.eta0 + np.dot(f.eta, cos_s)
        q_hist[0] = u * d * (1 - x_s / length) - np.dot(rate, sin_s)
        if noise_m > 0.0:
            eta_hist[0] += noise_m * rng.normal()
            q_hist[0] += c0 * noise_m * rng.normal()
        u = float(np.dot(h_eta, eta_hist) + np.dot(h_q, q_hist))
        x_inlet += u * dt
        x_max = max(x_max, abs(x_inlet))
        for _ in range(substeps):
            f.step(u, dt / substeps)
    if amplitude_m == 0.0:
        return (float(np.sqrt(2.0 * f.energy() / (G * length))), x_max), shares
    return float(np.sqrt(f.energy() / e_in)), shares


def self_check():
    failures = []
    rng = np.random.default_rng(1)
    f = ModalFlume(0.325, 6.0, 1500)
    f.eta = rng.normal(size=1500) * np.exp(-f.kap / 20.0) * 1e-3
    f.psi = rng.normal(size=1500) * np.exp(-f.kap / 20.0) * 1e-3
    u = 0.02
    for x in (0.3, 1.0, 2.5):
        dx = 1e-5
        dqdx = (f.flux(x + dx, u) - f.flux(x - dx, u)) / (2 * dx)
        err = abs(f.elevation_rate(x, u) + dqdx) / max(abs(dqdx), 1e-12)
        if err > 1e-5:
            failures.append(f"continuity at x = {x}: relative error {err:.2e}")
    for gain, want in ((0.0, 1.0), (0.5, 0.5), (1.1, 0.1)):
        r, _ = packet(1.0, 0.325, 3 * 0.325, 200, 100, 8.0, 4.0, 1.5, gain=gain)
        if abs(r - want) > 0.005:
            failures.append(f"gain {gain}: |R| {r:.4f}, expected {want} (linear loop, near-exact absorber)")
    for line in failures:
        print("FAIL:", line)
    print("two-signal study self-check", "failed" if failures else "passed")
    return not failures


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--depth-m", type=float, default=0.325)
    ap.add_argument("--xs-over-h", default="2,2.5,3,4,5", help="sections x_s / h to scan")
    ap.add_argument("--kh", default="0.3,0.5,0.75,1.0,1.5,2.0")
    ap.add_argument("--steps-per-period", type=float, default=200.0)
    ap.add_argument("--modes-per-depth", type=float, default=100.0)
    ap.add_argument("--taps-s", type=float, default=8.0, help="FIR length [s]")
    ap.add_argument("--substeps", type=int, default=1, help="flume steps per filter step (U held over the filter's)")
    ap.add_argument("--kh-max", type=float, default=4.0, help="the filters' response is full below this kh")
    ap.add_argument("--taper", type=float, default=1.5, help="... and zero above taper * kh_max")
    ap.add_argument("--out", help="folder for two_signal_inlet.csv and .png")
    ap.add_argument("--png", help="also write the plot here")
    ap.add_argument("--compare", action="append", default=[],
                    help="CSV:LABEL, a `flume controller` controller_measured.csv to plot beside (repeatable)")
    ap.add_argument("--self-check", action="store_true")
    a = ap.parse_args()
    if a.self_check:
        raise SystemExit(0 if self_check() else 1)
    if not a.out:
        ap.error("--out is required (or --self-check)")
    os.makedirs(a.out, exist_ok=True)
    khs = [float(v) for v in a.kh.split(",")]
    rows = []
    for xs in [float(v) for v in a.xs_over_h.split(",")]:
        for kh in khs:
            r, shares = packet(kh, a.depth_m, xs * a.depth_m, a.steps_per_period, a.modes_per_depth, a.taps_s,
                               a.kh_max, a.taper, substeps=a.substeps)
            rows.append({"xs_over_h": xs, "kh": kh, "R": r, "noncausal_eta": shares[0], "noncausal_Q": shares[1]})
            print(f"x_s = {xs:g} h, kh {kh:.2f}: |R| {r:.4f} (kernels' non-causal share {shares[0]:.3f}, "
                  f"{shares[1]:.3f})", flush=True)
    with open(os.path.join(a.out, "two_signal_inlet.csv"), "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(9.5, 4.2))
    for xs in sorted({r["xs_over_h"] for r in rows}):
        sel = [r for r in rows if r["xs_over_h"] == xs]
        ax.plot([r["kh"] for r in sel], [100 * r["R"] for r in sel], "o-", label=f"two signals, x_s = {xs:g} h")
    for spec in a.compare:
        path, label = spec.rsplit(":", 1)
        with open(path, newline="") as fh:
            got = list(csv.DictReader(fh))
        ax.plot([float(r["kh"]) for r in got], [100 * float(r["R_measured"]) for r in got], "s--", color="0.4",
                label=label)
    ax.axhline(2.0, color="k", ls=":", lw=1)
    ax.axhline(1.0, color="k", ls="--", lw=1)
    ax.set_xlabel("kh")
    ax.set_ylabel("|R| [%]")
    ax.set_yscale("log")
    ax.set_title(f"packet re-reflection, modal flume, h = {a.depth_m} m, T/{a.steps_per_period:g}, "
                 f"{a.taps_s:g} s FIR")
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    for path in [os.path.join(a.out, "two_signal_inlet.png")] + ([a.png] if a.png else []):
        fig.savefig(path, dpi=110)
    print("wrote", os.path.join(a.out, "two_signal_inlet.csv"))


if __name__ == "__main__":
    main()
