#pragma once
// The solver's whole state and its phases; Fluid (sph/fluid.hpp) is the public face of this.

#include "sph/core/cell_sort.hpp"
#include "sph/core/rate_evaluation.hpp"
#include "sph/fluid.hpp"
#include "sph/physics/paddle_trajectory.hpp"
#include "sph/physics/shepard_filter.hpp"
#include "sph/physics/time_integrator.hpp"
#include "sph/physics/variable_time_step.hpp"

#include <optional>

namespace coflume::sph {

struct FluidState {
  FluidSetup setup;
  double d0_m = 0.0;
  RateModel model;
  TimeIntegrator integrator;
  IntegrationTerms terms;
  VariableTimeStep time_step;
  std::optional<ShepardFilter> shepard;

  ParticleStore particles;
  CellStarts fluid_cells, boundary_cells;
  ThreadSplit split;   // each thread's columns and fluid particles, after every sort
  SortScratch scratch;
  TimeStepLimits limits;

  double time_s = 0.0;
  std::int64_t steps = 0;
  double last_dt_s = 0.0;
  PaddleMotion paddle_now;            // at time_s; the cached rates were evaluated with it
  double paddle_acceleration_m_s2 = 0.0;  // dU/dt with which they were evaluated (adami_walls' a_w)
  PaddleMotion next_start, next_end;  // motion for the next step
  bool motion_set = false;
  // Wall time of the two costly phases since construction (a run's profile; not part of the state).
  struct PhaseWallTimes {
    double neighbour_lists_s = 0.0, rates_s = 0.0;
  } phase_wall;

  explicit FluidState(FluidSetup s);

  // Phases of a step (docs/physics.md).
  void update_neighbour_lists();                   // cell-linked lists, particles sorted by cell, split
  void evaluate_rates_now();                       // seed eqs. 8-9 (+ chosen terms) at this state
  // x = x_rest + X(t), u = U(t); the wall model's paddle velocity and acceleration dU/dt.
  void place_paddle(const PaddleMotion& motion, double acceleration_m_s2);
  void step(double dt_s);

  NeighbourLists lists() const { return {&fluid_cells, &boundary_cells, &split}; }
};

}  // namespace coflume::sph
