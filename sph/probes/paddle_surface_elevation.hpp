#pragma once
// Free-surface elevation on a gauge that rides with the paddle, at x = rest_x + X(t) + offset (X the
// current paddle displacement): the input of the absorbing controller (docs/theory.md: the gauge on the
// paddle face). eta = z_surface(x) - still_water_level [m], z_surface by free_surface_z_m. Keep the
// offset above ~2h: closer, the paddle truncates the kernel support and eta reads low
// (free_surface.hpp).

#include "sph/probes/probe_context.hpp"

#include <string>

namespace coflume::sph {

struct PaddleSurfaceElevationSpec {
  std::string name;
  double offset_m = 0.0;             // distance in front of the paddle face (> 0: into the flume)
  double still_water_level_m = 0.0;
  double z_bottom_m = 0.0;
  double z_top_m = 0.0;
};

// Throws std::invalid_argument naming the probe when z_top_m <= z_bottom_m or offset_m < 0.
void validate(const PaddleSurfaceElevationSpec& spec);

// The gauge's current x [m].
double gauge_x_m(const PaddleSurfaceElevationSpec& spec, const ProbeContext& context);

// eta [m]; NaN when the gauge is dry or the surface is above z_top_m.
double evaluate(const PaddleSurfaceElevationSpec& spec, const ProbeContext& context);

}  // namespace coflume::sph
