// Incident/reflected separation against synthetic records with known waves (exact oracle) and
// against the closed-form Goda & Suzuki formula of docs/theory.md section 5 (independent oracle).
#include "wavemaker/analysis/wave_separation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace coflume::wavemaker {
namespace {

constexpr double kPi = std::numbers::pi;
// Seed case: T = 1.3 s, h = 0.325 m -> k = 3.108953 1/m (docs/theory.md worked example).
constexpr double kOmega = 2.0 * kPi / 1.3;
constexpr double kK = 3.1089528910899378;

// eta(x, t) = Re{(A_I e^{-ikx} + A_R e^{ikx}) e^{iwt}} plus an optional second harmonic that the
// first-harmonic analysis must ignore.
double elevation(double x, double t, Complex ai, Complex ar, double second = 0.0) {
  const Complex z = ai * std::exp(Complex(0, -kK * x)) + ar * std::exp(Complex(0, kK * x));
  return std::real(z * std::exp(Complex(0, kOmega * t))) + second * std::cos(2.0 * kOmega * t + 0.3);
}

struct Record {
  std::vector<double> t, eta;
};

Record record(double x, Complex ai, Complex ar, double dt, double jitter, double second = 0.0) {
  Record r;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (double t = 0.0; t <= 14.0; t += dt * (1.0 + u(rng))) {
    r.t.push_back(t);
    r.eta.push_back(elevation(x, t, ai, ar, second));
  }
  return r;
}

TEST(WaveSeparation, HarmonicAmplitudeOfACosineIsExactOnUniformSamples) {
  // Trapezoidal rule over whole periods of a periodic signal, window ends on samples: exact to
  // rounding (with ends between samples the linear end interpolation costs ~1e-9 here).
  const Complex want(0.05, -0.02);  // eta = 0.05 cos wt + 0.02 sin wt
  Record r;
  for (int i = 0; i <= 4000; ++i) {
    const double t = i * 1.3 / 200.0;
    r.t.push_back(t);
    r.eta.push_back(std::real(want * std::exp(Complex(0, kOmega * t))));
  }
  const Complex z = harmonic_amplitude(r.t, r.eta, kOmega, 2.6, 15.6);
  EXPECT_NEAR(std::real(z), 0.05, 1e-12);
  EXPECT_NEAR(std::imag(z), -0.02, 1e-12);
}

TEST(WaveSeparation, TwoGaugesRecoverKnownIncidentAndReflectedWaves) {
  const Complex ai = std::polar(0.07, 0.4), ar = std::polar(0.021, -1.1);
  const double x1 = 2.64, x2 = 3.0;  // dl / L = 0.18
  const Record r1 = record(x1, ai, ar, 1.3 / 400, 0.0), r2 = record(x2, ai, ar, 1.3 / 400, 0.0);
  const SeparatedWaves w = goda_suzuki(x1, harmonic_amplitude(r1.t, r1.eta, kOmega, 1.0, 13.0), x2,
                                       harmonic_amplitude(r2.t, r2.eta, kOmega, 1.0, 13.0), kK);
  EXPECT_NEAR(w.incident_amplitude_m, 0.07, 1e-9);
  EXPECT_NEAR(w.reflected_amplitude_m, 0.021, 1e-9);
  EXPECT_NEAR(w.reflection_coefficient, 0.3, 1e-8);
  EXPECT_NEAR(std::arg(w.incident), 0.4, 1e-8);
}

TEST(WaveSeparation, TwoGaugeSolveEqualsTheClosedFormGodaSuzukiFormula) {
  // docs/theory.md section 5, with eta_j = A_j cos wt + B_j sin wt, gauge 2 farther from the paddle:
  // a_I,R = sqrt[(A2 - A1 cos k dl -/+ B1 sin k dl)^2 + (B2 +/- A1 sin k dl - B1 cos k dl)^2] / (2|sin k dl|)
  const Complex ai = std::polar(0.05, 1.0), ar = std::polar(0.02, 2.5);
  const double x1 = 1.0, x2 = 1.45;
  const Complex z1 = ai * std::exp(Complex(0, -kK * x1)) + ar * std::exp(Complex(0, kK * x1));
  const Complex z2 = ai * std::exp(Complex(0, -kK * x2)) + ar * std::exp(Complex(0, kK * x2));
  const double a1 = std::real(z1), b1 = -std::imag(z1), a2 = std::real(z2), b2 = -std::imag(z2);
  const double kd = kK * (x2 - x1), c = std::cos(kd), s = std::sin(kd);
  const double inc = std::hypot(a2 - a1 * c - b1 * s, b2 + a1 * s - b1 * c) / (2 * std::abs(s));
  const double ref = std::hypot(a2 - a1 * c + b1 * s, b2 - a1 * s - b1 * c) / (2 * std::abs(s));
  const SeparatedWaves w = goda_suzuki(x1, z1, x2, z2, kK);
  EXPECT_NEAR(w.incident_amplitude_m, inc, 1e-14);
  EXPECT_NEAR(w.reflected_amplitude_m, ref, 1e-14);
  EXPECT_NEAR(inc, 0.05, 1e-13);
  EXPECT_NEAR(ref, 0.02, 1e-13);
}

TEST(WaveSeparation, LeastSquaresOverThreeGaugesWithJitteredSamplingAndASecondHarmonic) {
  // Uneven sampling (+-30 % jitter) makes the trapezoid second order: at dt = T/400 the error in the
  // Fourier coefficient is ~1e-5 of the amplitude, hence the 2e-6 m tolerance on 0.07 m. The second
  // harmonic (29 % of the first, as in the seed case) lies outside the first-harmonic band.
  const Complex ai = std::polar(0.07, -0.2), ar = std::polar(0.01, 0.9);
  const std::vector<double> xs{2.64, 3.0, 3.36};
  std::vector<Complex> z;
  for (double x : xs) {
    const Record r = record(x, ai, ar, 1.3 / 400, 0.3, 0.02);
    z.push_back(harmonic_amplitude(r.t, r.eta, kOmega, 1.0, 13.0));
  }
  const SeparatedWaves w = separate_waves(xs, z, kK);
  EXPECT_NEAR(w.incident_amplitude_m, 0.07, 2e-6);
  EXPECT_NEAR(w.reflected_amplitude_m, 0.01, 2e-6);
  EXPECT_LT(w.rms_residual_m, 2e-6);
}

TEST(WaveSeparation, RefusesGaugesHalfAWavelengthApartAndTooFewGauges) {
  const double l = 2 * kPi / kK;
  EXPECT_THROW(goda_suzuki(1.0, 0.01, 1.0 + 0.5 * l, 0.01, kK), std::invalid_argument);
  EXPECT_THROW(goda_suzuki(1.0, 0.01, 1.0 + 0.02 * l, 0.01, kK), std::invalid_argument);
  const std::vector<double> xs{1.0, 1.0 + 0.5 * l, 1.0 + l};
  const std::vector<Complex> z{0.01, 0.01, 0.01};
  EXPECT_THROW(separate_waves(xs, z, kK), std::invalid_argument);
  const std::vector<double> one{1.0};
  const std::vector<Complex> z1{0.01};
  EXPECT_THROW(separate_waves(one, z1, kK), std::invalid_argument);
}

}  // namespace
}  // namespace coflume::wavemaker
