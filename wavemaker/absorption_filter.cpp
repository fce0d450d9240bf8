#include "wavemaker/absorption_filter.hpp"

#include "wavemaker/registry.hpp"

#include <cmath>
#include <iterator>
#include <stdexcept>

namespace coflume::wavemaker {

namespace {

constexpr int kMaxUserOrder = 6;

// docs/theory.md section 2: one-state causal fit of omega/(c0 + i c_e) over kh in [0.05, 2].
constexpr double kG1A1 = 1.06448;
constexpr double kG1B1 = 0.80904;

// Second-order fit (ours; scripts/fit_rational_absorption.py, docs/wavemaker.md "Order-2 fit"):
// minimises the largest |R| over kh in [0.05, 2] (gauge at the paddle, 400 evanescent modes) subject
// to Re G >= 0 for Omega in [1e-3, 1e3], pole damping >= 0.6 (result: 0.98), poles no faster than
// Omega = 10 and G(inf) <= 2 sqrt(g/h). Max |R| 4.42 % for kh <= 2 (G1: 6.54 %). Ascending in s~.
constexpr double kG2N[] = {1.0, 0.24663, 0.08971};
constexpr double kG2D[] = {1.0, 0.41570, 0.04485};

// Fourth-order fit (ours; `scripts/fit_rational_absorption.py --order 4`, scipy's differential
// evolution, the same band and constraints as order 2; seeds 0-2 agree, a local optimum: seed 3 finds
// 2.44 %, docs/wavemaker.md): max |R| 2.74 % for kh <= 2;
// poles damped 0.60 (pair at |Omega| 2.49) and two real ones (Omega 2.27, 0.33); Re G >= 0.318
// sqrt(g/h) everywhere; |G| <= 2 sqrt(g/h). Ascending in s~.
constexpr double kG4N[] = {1.0, 3.65988, 2.87896, 0.99931, 0.43071};
constexpr double kG4D[] = {1.0, 3.94540, 3.16374, 1.20295, 0.21536};

std::vector<double> multiply(const std::vector<double>& p, const std::vector<double>& q) {
  std::vector<double> r(p.size() + q.size() - 1, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < q.size(); ++j) r[i + j] += p[i] * q[j];
  return r;
}

void trim(std::vector<double>& p) {
  while (p.size() > 1 && p.back() == 0.0) p.pop_back();
}

[[noreturn]] void unknown_filter(const std::string& name) {
  std::string msg = "wavemaker: absorption filter '" + name + "' is not known; known filters:";
  for (auto n : known_absorption_filters()) msg += " " + std::string(n);
  throw std::invalid_argument(msg);
}

}  // namespace

std::complex<double> RationalFunction::operator()(std::complex<double> s) const {
  auto eval = [&](const std::vector<double>& p) {
    std::complex<double> v = 0.0;
    for (std::size_t i = p.size(); i-- > 0;) v = v * s + p[i];
    return v;
  };
  return eval(numerator) / eval(denominator);
}

RationalFunction rational_fit_coefficients(int order) {
  if (order == 1) return {{1.0, kG1B1}, {1.0, kG1A1}};
  if (order == 2) return {{std::begin(kG2N), std::end(kG2N)}, {std::begin(kG2D), std::end(kG2D)}};
  if (order == 4) return {{std::begin(kG4N), std::end(kG4N)}, {std::begin(kG4D), std::end(kG4D)}};
  throw std::invalid_argument("wavemaker: absorption.rational_fit_order must be 1, 2 or 4, got " +
                              std::to_string(order));
}

AbsorptionFilter::AbsorptionFilter(const AbsorptionConfig& config, double depth_m, double gauge_distance_m,
                                   double gravity, const InBandCorrection& correction)
    : name_(config.filter) {
  if (!(depth_m > 0.0)) throw std::invalid_argument("wavemaker: depth_m must be > 0");
  if (!(gauge_distance_m >= 0.0)) throw std::invalid_argument("wavemaker: gauge_distance_m must be >= 0");
  const double tau_s = std::sqrt(depth_m / gravity);  // s~ = s tau
  const double gain_k = std::sqrt(gravity / depth_m);  // K = sqrt(g/h) [1/s]

  RationalFunction rf;
  if (config.filter == "none") {
    rf = {{0.0}, {1.0}};
  } else if (config.filter == "shallow_water_gain") {
    rf = {{1.0}, {1.0}};
  } else if (config.filter == "rational_fit") {
    rf = rational_fit_coefficients(config.rational_fit_order);
  } else if (config.filter == "user_rational") {
    rf = {config.user_numerator, config.user_denominator};
    trim(rf.numerator);
    trim(rf.denominator);
    if (rf.numerator.empty() || rf.denominator.empty())
      throw std::invalid_argument("wavemaker: user_rational needs absorption.user_numerator and absorption.user_denominator");
    if (rf.denominator.size() > kMaxUserOrder + 1)
      throw std::invalid_argument("wavemaker: absorption.user_denominator degree must be <= 6");
    if (rf.numerator.size() > rf.denominator.size())
      throw std::invalid_argument("wavemaker: absorption.user_numerator degree must not exceed the denominator's (a causal filter)");
    if (rf.denominator.front() == 0.0)
      throw std::invalid_argument("wavemaker: absorption.user_denominator[0] must be non-zero");
    for (double v : rf.numerator) if (!std::isfinite(v)) throw std::invalid_argument("wavemaker: absorption.user_numerator must be finite");
    for (double v : rf.denominator) if (!std::isfinite(v)) throw std::invalid_argument("wavemaker: absorption.user_denominator must be finite");
  } else {
    unknown_filter(config.filter);
  }
  if (config.compensate_gauge_distance && gauge_distance_m > 0.0 && config.filter != "none") {
    const double half = 0.5 * gauge_distance_m / depth_m;  // (x_g / sqrt(g h)) / tau / 2
    rf.numerator = multiply(rf.numerator, {1.0, -half});
    rf.denominator = multiply(rf.denominator, {1.0, half});
  }
  if (!(correction.gain > 0.0) || !std::isfinite(correction.gain) || !(correction.delay_s >= 0.0) ||
      !std::isfinite(correction.delay_s))
    throw std::invalid_argument("wavemaker: the in-band correction needs a finite gain > 0 and delay >= 0");
  if (config.filter != "none") {
    for (double& v : rf.numerator) v *= correction.gain;
    if (correction.delay_s > 0.0) {
      const double half = 0.5 * correction.delay_s / tau_s;
      rf.numerator = multiply(rf.numerator, {1.0, -half});
      rf.denominator = multiply(rf.denominator, {1.0, half});
    }
  }

  // Realise in controllable canonical form in s~, then rescale time: d/dt = (1/tau) d/dt~.
  const int n = static_cast<int>(rf.denominator.size()) - 1;
  const double lead = rf.denominator.back();
  std::vector<double> den(rf.denominator.size()), num(rf.denominator.size(), 0.0);
  for (std::size_t i = 0; i < den.size(); ++i) den[i] = rf.denominator[i] / lead;
  for (std::size_t i = 0; i < rf.numerator.size(); ++i) num[i] = rf.numerator[i] / lead;
  const double direct = num[static_cast<std::size_t>(n)];  // feed-through (0 unless deg N == deg D)
  a_ = Eigen::MatrixXd::Zero(n, n);
  b_ = Eigen::VectorXd::Zero(n);
  c_ = Eigen::RowVectorXd::Zero(n);
  for (int i = 0; i + 1 < n; ++i) a_(i, i + 1) = 1.0 / tau_s;
  for (int j = 0; j < n; ++j) {
    a_(n - 1, j) = -den[static_cast<std::size_t>(j)] / tau_s;
    c_(j) = gain_k * (num[static_cast<std::size_t>(j)] - direct * den[static_cast<std::size_t>(j)]);
  }
  if (n > 0) b_(n - 1) = 1.0 / tau_s;
  d_ = gain_k * direct;
  if (n > 0) {
    const Eigen::VectorXcd poles = a_.eigenvalues();
    for (int i = 0; i < n; ++i)
      if (!(poles(i).real() < 0.0))
        throw std::invalid_argument("wavemaker: absorption filter '" + name_ +
                                    "' has a pole in the closed right half plane (unstable): its denominator must be Hurwitz");
  }
}

std::complex<double> AbsorptionFilter::gain(double omega) const {
  const int n = state_count();
  if (n == 0) return d_;
  const std::complex<double> s(0.0, omega);
  const Eigen::MatrixXcd m = s * Eigen::MatrixXcd::Identity(n, n) - a_.cast<std::complex<double>>();
  const Eigen::VectorXcd x = m.partialPivLu().solve(b_.cast<std::complex<double>>());
  return (c_.cast<std::complex<double>>() * x)(0) + d_;
}

double AbsorptionFilter::derivative(const double* q, double e, double* dq) const {
  const int n = state_count();
  double u = d_ * e;
  for (int i = 0; i < n; ++i) {
    double v = b_(i) * e;
    for (int j = 0; j < n; ++j) v += a_(i, j) * q[j];
    dq[i] = v;
    u += c_(i) * q[i];
  }
  return u;
}

double AbsorptionFilter::output(const double* q, double e) const {
  double u = d_ * e;
  for (int i = 0; i < state_count(); ++i) u += c_(i) * q[i];
  return u;
}

}  // namespace coflume::wavemaker
