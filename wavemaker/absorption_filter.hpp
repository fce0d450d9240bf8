#pragma once
// Active-absorption filters (docs/theory.md section 2): a causal, rational transfer function G from the
// elevation error e = eta_target - eta_measured [m] to a paddle-velocity correction U_c [m/s],
// realised as a small state-space system  q' = A q + B e,  U_c = C q + D e  for the ODE solver.
// Every filter is written in the nondimensional Laplace variable s~ = s sqrt(h/g):
//   G(s) = sqrt(g/h) N(s~) / D(s~),
// so one design serves every depth. Filters by name (known_absorption_filters()):
//   none                no absorption (G = 0)
//   shallow_water_gain  G = sqrt(g/h), the kh -> 0 limit (the seed's model, DualSPHysics)
//   rational_fit        a causal fit of the ideal gain omega/(c0 + i c_e); order 1 is docs/theory.md's G1
//                       (1 + 0.80904 s~)/(1 + 1.06448 s~), orders 2 and 4 our fits (docs/wavemaker.md)
//   user_rational       the user's N and D coefficients (ascending powers of s~)
// Optional gauge-distance compensation appends a first-order Pade delay of x_g / sqrt(g h): the
// reflected wave reaches a gauge at x_g that much before it reaches the paddle.

#include <Eigen/Dense>

#include <complex>
#include <limits>
#include <string>
#include <vector>

namespace coflume::wavemaker {

// Configuration of the absorption filter. Units in the names; each default written here is the
// documented default of the YAML binding.
struct AbsorptionConfig {
  // Name from known_absorption_filters(). Default "rational_fit".
  std::string filter = "rational_fit";
  // rational_fit only: 1 (docs/theory.md G1, fitted over kh 0.05..2), 2 or 4 (our fits over kh
  // 0.05..2: max |R| 4.42 % and 2.74 %). Default 1; one of {1, 2, 4}.
  int rational_fit_order = 1;
  // user_rational only: N(s~) = n0 + n1 s~ + ..., D(s~) = d0 + d1 s~ + ... (dimensionless, ascending
  // powers). Required for user_rational; deg N <= deg D <= 6, d0 != 0, all poles in the open left
  // half plane (checked).
  std::vector<double> user_numerator;
  std::vector<double> user_denominator;
  // Append the gauge-distance delay compensation (first-order Pade of x_g/sqrt(g h)). Default false.
  bool compensate_gauge_distance = false;
  // Second-order mean-level compensation (mean_level_compensation.hpp): design period T [s] whose
  // wavenumber sets the coefficient 2 k coth(2kh); 0 (default) = off; bounds >= 0.
  double mean_level_period_s = 0.0;
  // Its low-pass time constant [s]; NaN (default) = mean_level_period_s / 2; bounds > 0.
  double mean_level_time_constant_s = std::numeric_limits<double>::quiet_NaN();

  bool operator==(const AbsorptionConfig&) const = default;
};

// A gain and a first-order Pade delay appended to a filter: G -> gain G (1 - s T/2)/(1 + s T/2), an
// all-pass lag of 2 atan(omega T/2). The drift correction's fold (drift_correction.hpp) uses it to
// undo its own gain and phase lead at one design frequency.
struct InBandCorrection {
  double gain = 1.0;     // > 0
  double delay_s = 0.0;  // T >= 0
};

// Nondimensional rational function N(s~)/D(s~), ascending coefficients.
struct RationalFunction {
  std::vector<double> numerator;
  std::vector<double> denominator;
  std::complex<double> operator()(std::complex<double> s_tilde) const;
};

// The coefficients that rational_fit uses for an order (1 or 2).
RationalFunction rational_fit_coefficients(int order);

// A continuous-time SISO state-space filter in physical units (seconds).
class AbsorptionFilter {
 public:
  // Build the named filter for depth h [m] and gauge distance x_g [m], with an optional in-band
  // correction (ignored for filter none). Throws std::invalid_argument naming the field on bad input
  // (unknown name lists the known names).
  AbsorptionFilter(const AbsorptionConfig& config, double depth_m, double gauge_distance_m,
                   double gravity_m_per_s2, const InBandCorrection& correction = {});

  int state_count() const { return static_cast<int>(b_.size()); }
  const Eigen::MatrixXd& a() const { return a_; }
  const Eigen::VectorXd& b() const { return b_; }
  const Eigen::RowVectorXd& c() const { return c_; }
  double d() const { return d_; }

  // G(i omega) of the continuous filter [m/s per m = 1/s].
  std::complex<double> gain(double omega_rad_per_s) const;
  // Evaluate q' = A q + B e into dq (size state_count()) and return U_c = C q + D e.
  double derivative(const double* q, double error_m, double* dq) const;
  double output(const double* q, double error_m) const;

  const std::string& name() const { return name_; }

 private:
  std::string name_;
  Eigen::MatrixXd a_;
  Eigen::VectorXd b_;
  Eigen::RowVectorXd c_;
  double d_ = 0.0;
};

}  // namespace coflume::wavemaker
