#pragma once
// RAII wrapper around SUNDIALS 6.4 (CVODE, or explicit ARKODE/ERKStep) for the controller's small ODE
// system. Nobody outside this class touches a SUNDIALS handle or return code.
//
// Life cycle: construct once (allocates the SUNContext, the vector and the solver memory), then call
// advance(t0, t1, y) once per communication step: it re-initialises the solver at (t0, y) - the inputs
// jump at every communication step, so no history may be carried over - sets the first internal
// step and the stop time t1 and integrates exactly to it (CV_NORMAL with a stop time: no
// interpolation), writing y(t1) back into y. advance() does not allocate.
// Errors: std::invalid_argument for a bad configuration, std::runtime_error (with the SUNDIALS flag
// name and message) when the solver fails.

#include <functional>
#include <memory>
#include <string>

namespace coflume::wavemaker {

struct OdeSolverConfig {
  // Name from known_ode_solvers(): "cvode" (Adams-Moulton, fixed-point iteration; non-stiff) or
  // "arkode_explicit" (ERKStep, default embedded Runge-Kutta pair). Default "cvode".
  std::string method = "cvode";
  // Relative tolerance [-]. Default 1e-8 (paddle position to ~1e-10 m over a T/100 step, far below
  // any fluid error; docs/performance_wavemaker.md gives cost against tolerance); bounds (0, 1e-2].
  double relative_tolerance = 1e-8;
  // Absolute tolerance on every state [state units: m for positions, m for filter states].
  // Default 1e-12; bounds > 0.
  double absolute_tolerance = 1e-12;
  // Internal steps allowed per communication step. Default 100000; bounds >= 1.
  long max_internal_steps = 100000;
  // CVODE only. "fixed_point": Adams-Moulton with fixed-point iteration (non-stiff); or
  // "newton_constant_jacobian": BDF with Newton iteration on a dense Jacobian computed once at
  // construction as J e_j = f(0, e_j) - f(0, 0) - exact only for an affine right-hand side
  // f = J y + b(t), which every controller system is. Default "fixed_point".
  std::string cvode_iteration = "fixed_point";
  // CVODE only: maximum method order, 0 for the method's default (Adams 12, BDF 5); bounds 0..12.
  int cvode_max_order = 0;
  // First internal step as a fraction of the communication step (t1 - t0). Negative (default):
  // the method's default (CVODE 1e-4, ARKODE 0.3; see ode_integrator.cpp); 0: the solver's own
  // estimate (costs right-hand-side evaluations); bounds <= 1.
  double initial_step_fraction = -1.0;

  bool operator==(const OdeSolverConfig&) const = default;
};

// Work of the last advance() (deterministic proxies of its cost; for benchmarks and tests).
struct OdeStepStatistics {
  long rhs_evaluations = 0;
  long internal_steps = 0;
  long nonlinear_iterations = 0;  // CVODE only
  long error_test_failures = 0;
  long linear_solver_setups = 0;  // CVODE newton only
};

class OdeIntegrator {
 public:
  // dy/dt = f(t, y): writes ydot (size n) from y (size n).
  using RightHandSide = std::function<void(double t_s, const double* y, double* ydot)>;

  OdeIntegrator(int state_count, RightHandSide rhs, const OdeSolverConfig& config);
  ~OdeIntegrator();
  OdeIntegrator(const OdeIntegrator&) = delete;
  OdeIntegrator& operator=(const OdeIntegrator&) = delete;

  // Re-initialise at (t0_s, y) and integrate to t1_s > t0_s; y is overwritten with y(t1_s).
  void advance(double t0_s, double t1_s, double* y);

  int state_count() const { return n_; }
  const std::string& method() const { return method_; }
  // Right-hand-side evaluations in the last advance() (for benchmarks).
  long last_rhs_evaluations() const { return stats_.rhs_evaluations; }
  const OdeStepStatistics& last_statistics() const { return stats_; }

 private:
  struct Impl;
  int n_;
  std::string method_;
  double initial_step_fraction_ = 0.0;
  OdeStepStatistics stats_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace coflume::wavemaker
