#pragma once
// All probe kinds behind one variant, for the recorders in coupling/: a scene's probe list becomes a
// std::vector<ProbeSpec>, each evaluated after a step with evaluate(spec, context). Kind names (the
// scene's `type:`) and units (for CSV headers, e.g. "eta_paddle_m") come from here.

#include "sph/probes/depth_integrated_flux.hpp"
#include "sph/probes/front_position.hpp"
#include "sph/probes/overtopping_volume.hpp"
#include "sph/probes/paddle_surface_elevation.hpp"
#include "sph/probes/point_pressure.hpp"
#include "sph/probes/run_up.hpp"
#include "sph/probes/surface_elevation.hpp"

#include <string>
#include <string_view>
#include <variant>

namespace coflume::sph {

using ProbeSpec = std::variant<SurfaceElevationSpec, PaddleSurfaceElevationSpec, PointPressureSpec,
                               OvertoppingVolumeSpec, RunUpSpec, FrontPositionSpec, DepthIntegratedFluxSpec>;

// surface_elevation | paddle_surface_elevation | point_pressure | overtopping_volume | run_up |
// front_position | depth_integrated_flux
std::string_view probe_kind(const ProbeSpec& spec);
// Unit suffix of the value: m | Pa | m3_per_m | m2_per_s.
std::string_view probe_unit(const ProbeSpec& spec);
const std::string& probe_name(const ProbeSpec& spec);

// Throws std::invalid_argument naming the probe (spec checks, then the context's fields).
void validate(const ProbeSpec& spec, const ProbeContext& context);
// The checks that need no fluid (segment lengths, bands, boxes): the scene loader runs them so that
// `flume check` refuses what `flume run` would. Throws std::invalid_argument naming the probe.
void validate(const ProbeSpec& spec);
double evaluate(const ProbeSpec& spec, const ProbeContext& context);

}  // namespace coflume::sph
