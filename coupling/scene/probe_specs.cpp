#include "coupling/scene/scene.hpp"

#include <algorithm>

namespace coflume::scene {

namespace {
sph::ProbeSpec to_spec(const ProbeRequest& p, const Scene& s) {
  const double z_bottom = s.geometry.domain.z_min_m, z_top = s.geometry.domain.z_max_m;
  if (p.kind == "surface_elevation")
    return sph::SurfaceElevationSpec{p.name, p.x_m, s.still_water_level_m, z_bottom, z_top};
  if (p.kind == "paddle_surface_elevation")
    return sph::PaddleSurfaceElevationSpec{p.name, p.offset_m, s.still_water_level_m, z_bottom, z_top};
  if (p.kind == "point_pressure") return sph::PointPressureSpec{p.name, p.x_m, p.z_m};
  if (p.kind == "overtopping_volume") return sph::OvertoppingVolumeSpec{p.name, p.region_m};
  if (p.kind == "run_up")
    return sph::RunUpSpec{p.name, p.from_m, p.to_m, p.band_m, s.still_water_level_m};
  if (p.kind == "front_position") return sph::FrontPositionSpec{p.name, p.floor_z_m, p.band_m};
  if (p.kind == "depth_integrated_flux") return sph::DepthIntegratedFluxSpec{p.name, p.x_m, z_bottom, z_top};
  // The schema admits only the kinds above; reaching this is a schema/loader mismatch.
  throw std::logic_error("probe kind '" + p.kind + "' has no SPH probe");
}
}  // namespace

double still_water_depth_m(const Scene& scene) {
  if (scene.fluid == "hybrid") return scene.hybrid.far_depth_m;
  return scene.fluid == "linear" ? scene.linear.depth_m : scene.physics.eos.depth_ref_m;
}

const ProbeRequest* find_absorption_gauge(const std::vector<ProbeRequest>& probes) {
  const auto gauge = std::find_if(probes.begin(), probes.end(),
                                  [](const ProbeRequest& p) { return p.kind == "paddle_surface_elevation"; });
  return gauge == probes.end() ? nullptr : &*gauge;
}

const ProbeRequest* controller_gauge(const Scene& scene) {
  return find_absorption_gauge(scene.fluid == "hybrid" ? scene.hybrid.far_probes : scene.probes);
}

std::vector<sph::ProbeSpec> probe_specs(const Scene& scene) {
  std::vector<sph::ProbeSpec> specs;
  for (const auto& p : scene.probes) specs.push_back(to_spec(p, scene));
  return specs;
}

}  // namespace coflume::scene
