#include "sph/probes/probe.hpp"

namespace coflume::sph {
namespace {

struct KindAndUnit {
  std::string_view kind, unit;
};

KindAndUnit kind_and_unit(const SurfaceElevationSpec&) { return {"surface_elevation", "m"}; }
KindAndUnit kind_and_unit(const PaddleSurfaceElevationSpec&) { return {"paddle_surface_elevation", "m"}; }
KindAndUnit kind_and_unit(const PointPressureSpec&) { return {"point_pressure", "Pa"}; }
KindAndUnit kind_and_unit(const OvertoppingVolumeSpec&) { return {"overtopping_volume", "m3_per_m"}; }
KindAndUnit kind_and_unit(const RunUpSpec&) { return {"run_up", "m"}; }
KindAndUnit kind_and_unit(const FrontPositionSpec&) { return {"front_position", "m"}; }
KindAndUnit kind_and_unit(const DepthIntegratedFluxSpec&) { return {"depth_integrated_flux", "m2_per_s"}; }

}  // namespace

std::string_view probe_kind(const ProbeSpec& spec) {
  return std::visit([](const auto& s) { return kind_and_unit(s).kind; }, spec);
}

std::string_view probe_unit(const ProbeSpec& spec) {
  return std::visit([](const auto& s) { return kind_and_unit(s).unit; }, spec);
}

const std::string& probe_name(const ProbeSpec& spec) {
  return std::visit([](const auto& s) -> const std::string& { return s.name; }, spec);
}

void validate(const ProbeSpec& spec) {
  std::visit([](const auto& s) { validate(s); }, spec);
}

void validate(const ProbeSpec& spec, const ProbeContext& context) {
  std::visit([](const auto& s) { validate(s); }, spec);
  validate_context(context, probe_name(spec));
}

double evaluate(const ProbeSpec& spec, const ProbeContext& context) {
  return std::visit([&](const auto& s) { return evaluate(s, context); }, spec);
}

}  // namespace coflume::sph
