// Oracles 3-5 of docs/theory.md section 6: the filter's frequency response as integrated by the real
// solver, passivity of the discretised filter up to Nyquist, causality and the step response.
#include "wavemaker/absorption_filter.hpp"
#include "wavemaker/ode_integrator.hpp"
#include "wavemaker/piston_controller.hpp"

#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <complex>
#include <numbers>

namespace coflume::wavemaker {
namespace {

constexpr double g = 9.81, h = 0.325;
constexpr double kPi = std::numbers::pi;

// Amplitude and phase of U_c(t) for e(t) = sin(w t), integrated by the real solver with the input
// evaluated inside the right-hand side; the last 2 of 12 periods are projected on sin and cos.
std::complex<double> integrated_response(const AbsorptionFilter& f, double omega, const std::string& method) {
  const int n = f.state_count();
  OdeSolverConfig sc;
  sc.method = method;
  sc.relative_tolerance = 1e-10;
  sc.absolute_tolerance = 1e-14;
  OdeIntegrator ode(n, [&](double t, const double* q, double* dq) { f.derivative(q, std::sin(omega * t), dq); }, sc);
  std::vector<double> q(static_cast<std::size_t>(n), 0.0);
  const double period = 2.0 * kPi / omega;
  const int per_period = 400;
  const double dt = period / per_period;
  std::complex<double> acc = 0.0;
  int count = 0;
  for (int k = 0; k < 12 * per_period; ++k) {
    const double t1 = (k + 1) * dt;
    ode.advance(k * dt, t1, q.data());
    if (k >= 10 * per_period) {
      const double u = f.output(q.data(), std::sin(omega * t1));
      // U = Re[G e^{i w t}] / i ... for e = sin = Re[-i e^{iwt}]: U = Re[-i G e^{iwt}] = |G| sin(wt + arg G).
      acc += u * std::complex<double>(std::sin(omega * t1), std::cos(omega * t1));
      ++count;
    }
  }
  return 2.0 * acc / static_cast<double>(count);  // = |G| e^{i arg G}
}

TEST(FilterFrequencyResponse, RationalFitIntegratedByCvodeAndArkodeMatchesAnalyticGain) {
  for (int order : {1, 2, 4}) {
    AbsorptionConfig cfg;
    cfg.filter = "rational_fit";
    cfg.rational_fit_order = order;
    const AbsorptionFilter f(cfg, h, 0.0, g);
    for (double kh : {0.3, 0.6, 1.0, 1.5, 2.0}) {
      const double omega = std::sqrt(g * (kh / h) * std::tanh(kh));
      const std::complex<double> analytic = f.gain(omega);
      for (const char* method : {"cvode", "arkode_explicit"}) {
        const std::complex<double> measured = integrated_response(f, omega, method);
        // Oracle 3: amplitude within 1e-4 (relative to |G|), phase within 0.01 degree.
        EXPECT_NEAR(std::abs(measured) / std::abs(analytic), 1.0, 1e-4) << method << " order " << order << " kh " << kh;
        EXPECT_NEAR(std::arg(measured / analytic) * 180.0 / kPi, 0.0, 0.01) << method << " order " << order << " kh " << kh;
      }
    }
  }
}

TEST(FilterFrequencyResponse, UserRationalAndGaugeCompensationIntegratedByCvodeMatchAnalyticGain) {
  AbsorptionConfig user;
  user.filter = "user_rational";
  user.user_numerator = {1.0, 0.3, 0.05};
  user.user_denominator = {1.0, 0.6, 0.2, 0.02};  // third order, Hurwitz
  AbsorptionConfig comp;
  comp.filter = "rational_fit";
  comp.compensate_gauge_distance = true;
  for (const auto& [cfg, xg] : {std::pair{user, 0.0}, std::pair{comp, 0.05}}) {
    const AbsorptionFilter f(cfg, h, xg, g);
    for (double kh : {0.3, 1.0, 2.0}) {
      const double omega = std::sqrt(g * (kh / h) * std::tanh(kh));
      const std::complex<double> ratio = integrated_response(f, omega, "cvode") / f.gain(omega);
      EXPECT_NEAR(std::abs(ratio), 1.0, 1e-4) << cfg.filter << " kh " << kh;
      EXPECT_NEAR(std::arg(ratio) * 180.0 / kPi, 0.0, 0.01) << cfg.filter << " kh " << kh;
    }
  }
}

TEST(FilterFrequencyResponse, G1StateSpaceEqualsTheoryFormula) {
  AbsorptionConfig cfg;
  cfg.filter = "rational_fit";
  const AbsorptionFilter f(cfg, h, 0.0, g);
  const double k = std::sqrt(g / h), tau = std::sqrt(h / g);
  for (double w = 0.1; w < 100.0; w *= 1.5) {
    const std::complex<double> s(0.0, w * tau);
    const std::complex<double> expected = k * (1.0 + 0.80904 * s) / (1.0 + 1.06448 * s);
    EXPECT_LT(std::abs(f.gain(w) - expected), 1e-12 * k);
  }
}

// ZOH-discretised filter as the fluid sees it: V_n = mean of U_c over step n for e held at e_n.
// x_{n+1} = Phi x_n + Gam e_n, V_n = Cb x_n + Db e_n; G_d(z) = Cb (zI - Phi)^{-1} Gam + Db.
std::complex<double> discretised_gain(const AbsorptionFilter& f, double dt, double theta) {
  const int n = f.state_count();
  if (n == 0) return f.d();
  // Augmented exponential: exp([[A, B, 0], [0, 0, 1], [0, 0, 0]] dt) gives Phi, int e^{A s} B, and the
  // double integral for the mean output.
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n + 2, n + 2);
  m.topLeftCorner(n, n) = f.a() * dt;
  m.block(0, n, n, 1) = f.b() * dt;
  m(n, n + 1) = 1.0;
  Eigen::MatrixXd big = Eigen::MatrixXd::Zero(2 * n + 2, 2 * n + 2);
  // Mean of x over the step: (1/dt) int_0^dt x(s) ds via the block [[M, I], [0, 0]].
  big.topLeftCorner(n + 2, n + 2) = m;
  big.block(0, n + 2, n, n) = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd e = big.exp();
  const Eigen::MatrixXd phi = e.topLeftCorner(n, n);
  const Eigen::VectorXd gam = e.block(0, n, n, 1);
  const Eigen::MatrixXd mean_phi = e.block(0, n + 2, n, n);           // int_0^1 e^{A dt s} ds
  // mean of the forced part: int_0^1 int_0^s e^{A dt r} B dt dr ds = column n+1 of exp(m) block
  const Eigen::MatrixXd em = m.exp();
  const Eigen::VectorXd mean_forced = em.block(0, n + 1, n, 1);
  const Eigen::RowVectorXd cb = f.c() * mean_phi;
  const double db = f.d() + (f.c() * mean_forced)(0);
  const std::complex<double> z = std::polar(1.0, theta);
  const Eigen::MatrixXcd zi = z * Eigen::MatrixXcd::Identity(n, n) - phi.cast<std::complex<double>>();
  const Eigen::VectorXcd x = zi.partialPivLu().solve(gam.cast<std::complex<double>>());
  return (cb.cast<std::complex<double>>() * x)(0) + db;
}

TEST(FilterPassivity, DiscretisedFiltersArePositiveRealUpToNyquist) {
  // Oracle 4: Re G_d(e^{i theta}) >= 0 on 1e4 frequencies up to Nyquist, for T/100 .. T/400 steps of
  // the seed period (dt 1.3e-2 .. 3.3e-3 s) and a coarse 0.05 s step.
  for (int order : {1, 2, 4}) {
    AbsorptionConfig cfg;
    cfg.filter = "rational_fit";
    cfg.rational_fit_order = order;
    const AbsorptionFilter f(cfg, h, 0.0, g);
    for (double dt : {1.3 / 100.0, 1.3 / 400.0, 0.05}) {
      double min_re = 1e300;
      for (int j = 1; j <= 10000; ++j) min_re = std::min(min_re, discretised_gain(f, dt, kPi * j / 10000.0).real());
      EXPECT_GT(min_re, 0.0) << "order " << order << " dt " << dt;
    }
  }
}

TEST(FilterPassivity, ControllerStepsReproduceTheDiscretisedGain) {
  // Ties oracle 4's G_d to the real controller: drive it with held sin samples and compare the mean
  // paddle velocity per step, (X_{n+1} - X_n)/dt, with G_d at the sample frequency (1e-6 relative).
  PistonControllerConfig c;
  c.depth_m = h;
  c.generation.signal = "none";
  c.drift.method = "none";
  c.solver.relative_tolerance = 1e-11;
  c.solver.absolute_tolerance = 1e-15;
  PistonController ctrl(c);
  const double omega = 2.0 * kPi / 1.3, dt = 1.3 / 50.0;
  const int steps = 50 * 20;
  std::complex<double> acc = 0.0;
  int count = 0;
  double x_prev = ctrl.paddle_position_m();
  for (int n = 0; n < steps; ++n) {
    // e = eta_t - eta_m = sin(w t_n)  ->  eta_m = -sin(w t_n)
    ctrl.set_measured_elevation_m(-std::sin(omega * n * dt));
    ctrl.do_step(n * dt, dt);
    const double v = (ctrl.paddle_position_m() - x_prev) / dt;
    x_prev = ctrl.paddle_position_m();
    if (n >= steps - 100) {
      acc += v * std::complex<double>(std::sin(omega * n * dt), std::cos(omega * n * dt));
      ++count;
    }
  }
  const std::complex<double> measured = 2.0 * acc / static_cast<double>(count);
  const std::complex<double> expected = discretised_gain(ctrl.filter(), dt, omega * dt);
  EXPECT_LT(std::abs(measured / expected - 1.0), 1e-6);
}

TEST(FilterCausality, NoOutputBeforeTheStepAndTheoryStepResponse) {
  // Oracle 5 with the real controller: zero output before an input step; U_c(0+) = K b1/a1 and
  // U_c(inf) = K for a unit step of e.
  PistonControllerConfig c;
  c.depth_m = h;
  c.generation.signal = "none";
  c.drift.method = "none";
  PistonController ctrl(c);
  const double k = std::sqrt(g / h);
  double t = 0.0;
  for (int n = 0; n < 100; ++n) {  // still input: exactly nothing moves
    ctrl.set_measured_elevation_m(0.0);
    ctrl.do_step(t, 0.01);
    t += 0.01;
    ASSERT_EQ(ctrl.paddle_velocity_m_per_s(), 0.0);
    ASSERT_EQ(ctrl.paddle_position_m(), 0.0);
  }
  ctrl.set_measured_elevation_m(-1.0);  // e = +1 m
  const double tiny = 1e-7;
  ctrl.do_step(t, tiny);
  t += tiny;
  // After 1e-7 s the one-state filter has moved by (1 - b1/a1)(1 - e^{-dt/tau_a}) ~ 1.2e-7 relative.
  EXPECT_NEAR(ctrl.paddle_velocity_m_per_s() / (k * 0.80904 / 1.06448), 1.0, 2e-6);
  const double tau_a = 1.06448 * std::sqrt(h / g);
  ctrl.do_step(t, 40.0 * tau_a);
  EXPECT_NEAR(ctrl.paddle_velocity_m_per_s() / k, 1.0, 1e-8);
}

TEST(FilterConstruction, UnknownAndUnstableFiltersAreRejectedWithTheirNames) {
  AbsorptionConfig cfg;
  cfg.filter = "magic";
  try {
    AbsorptionFilter f(cfg, h, 0.0, g);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("rational_fit"), std::string::npos) << e.what();
  }
  cfg.filter = "user_rational";
  cfg.user_numerator = {1.0};
  cfg.user_denominator = {1.0, -0.5};  // pole at s~ = +2
  EXPECT_THROW(AbsorptionFilter(cfg, h, 0.0, g), std::invalid_argument);
  cfg.user_denominator = {1.0, 0.5};
  const AbsorptionFilter f(cfg, h, 0.0, g);
  const double w = 3.0, tau = std::sqrt(h / g);
  EXPECT_LT(std::abs(f.gain(w) - std::sqrt(g / h) / (1.0 + 0.5 * std::complex<double>(0.0, w * tau))), 1e-12);
  cfg.user_numerator = {1.0, 2.0, 3.0};  // improper
  EXPECT_THROW(AbsorptionFilter(cfg, h, 0.0, g), std::invalid_argument);
}

TEST(FilterConstruction, GaugeCompensationIsAPadeDelayOfTheLongWaveTravelTime) {
  AbsorptionConfig cfg;
  cfg.filter = "shallow_water_gain";
  cfg.compensate_gauge_distance = true;
  const double xg = 0.05;
  const AbsorptionFilter f(cfg, h, xg, g);
  const double tau = xg / std::sqrt(g * h);
  for (double w : {1.0, 5.0, 10.0}) {
    const std::complex<double> s(0.0, w);
    EXPECT_LT(std::abs(f.gain(w) - std::sqrt(g / h) * (1.0 - s * tau / 2.0) / (1.0 + s * tau / 2.0)), 1e-12);
  }
}

}  // namespace
}  // namespace coflume::wavemaker
