#pragma once
// The SPH fluid as a co-simulation component: FluidComponent<sph::Fluid> (fluid_component.hpp)
// with one output, the free-surface elevation at the gauge riding in front of the paddle, which
// the controller absorbs:
//   eta_paddle_m  output  m   elevation at the paddle gauge, less its reading in still water at
//                             t = 0 when `tare` (the gauge zeroed before the test, as a physical wave
//                             gauge is: the SPH surface reads a few tenths of d0 low beside the paddle,
//                             and an uncorrected bias integrates into paddle drift, docs/theory.md section 3)
//   q_paddle_m2_per_s output m2/s the depth-integrated flux through the gauge's vertical line
//                             (sph::depth_integrated_flux_m2_per_s; only with `gauge_flux`: the hybrid's
//                             two-signal inlet)
// A dry or flooded gauge (no surface found) is an error, never a NaN handed to the controller.

#include "coupling/cosim/fluid_component.hpp"
#include "sph/fluid.hpp"
#include "sph/probes/paddle_surface_elevation.hpp"
#include "sph/probes/probe_context.hpp"

#include <memory>
#include <optional>

namespace coflume::cosim {

using SphFluidComponent = FluidComponent<sph::Fluid>;

struct SphFluidComponentResult {
  std::unique_ptr<SphFluidComponent> component;
  double paddle_gauge_tare_m = 0.0;  // subtracted from eta_paddle_m (0 when not tared)
};

// `paddle_gauge`: the gauge that feeds the controller (none: no output). `tare`: zero it on the built
// (settled) still water; `known_tare_m`: use this tare instead of reading one (a resumed run, whose
// fluid is restored from a checkpoint, keeps the tare its first start measured).
SphFluidComponentResult make_sph_fluid_component(
    sph::FluidSetup setup, std::optional<sph::PaddleSurfaceElevationSpec> paddle_gauge,
    double paddle_rest_x_m, bool tare, std::optional<double> known_tare_m = std::nullopt, bool gauge_flux = false);

// A probe context over the fluid's current state (borrows the fluid; valid until its next step).
sph::ProbeContext probe_context(const sph::Fluid& fluid, double paddle_rest_x_m);

}  // namespace coflume::cosim
