#include "sph/physics/registry.hpp"

#include "sph/physics/kernel.hpp"
#include "sph/physics/time_integrator.hpp"
#include "sph/physics/viscosity.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace coflume::sph {

namespace {
// Seed choice first in each list (Didier et al., seed study, "SPH numerical model").
constexpr std::array<std::string_view, 3> kKernels{"quadratic", "cubic_spline", "wendland_c2"};
constexpr std::array<std::string_view, 3> kViscosities{"sps_viscosity", "artificial_viscosity",
                                                        "laminar_viscosity"};
constexpr std::array<std::string_view, 3> kDensity{"continuity", "shepard_filter", "delta_sph"};
constexpr std::array<std::string_view, 2> kIntegrators{"predictor_corrector", "symplectic"};
constexpr std::array<std::string_view, 4> kWalls{"repulsive_walls", "dynamic_boundary", "adami_walls",
                                                 "mdbc_walls"};
}  // namespace

std::span<const std::string_view> known_kernels() { return kKernels; }
std::span<const std::string_view> known_viscosities() { return kViscosities; }
std::span<const std::string_view> known_density_treatments() { return kDensity; }
std::span<const std::string_view> known_time_integrators() { return kIntegrators; }
std::span<const std::string_view> known_wall_models() { return kWalls; }

void require_known_name(std::string_view key, const std::string& name,
                        std::span<const std::string_view> known) {
  if (std::find(known.begin(), known.end(), name) != known.end()) return;
  std::string list;
  for (const auto k : known) list += (list.empty() ? "" : ", ") + std::string(k);
  throw std::invalid_argument(std::string(key) + ": unknown name '" + name + "'; known: " + list);
}

// --- name -> implementation ---

Kernel make_kernel(const std::string& name, double h_m) {
  require_known_name("kernel.name", name, known_kernels());
  if (name == QuadraticKernel::kName) return QuadraticKernel(h_m);
  if (name == CubicSplineKernel::kName) return CubicSplineKernel(h_m);
  return WendlandC2Kernel(h_m);
}

double kernel_value(const Kernel& kernel, double r_m) {
  return std::visit(
      [&](const auto& k) { return r_m < k.support_m() ? k.w(r_m * r_m) : 0.0; }, kernel);
}

Viscosity make_viscosity(const ViscosityChoice& c, double h_m, double d0_m, double c0_m_s) {
  require_known_name("viscosity.name", c.name, known_viscosities());
  const double eta2 = 0.01 * h_m * h_m;
  const LaminarViscosity laminar{c.nu_m2_s, eta2};
  if (c.name == SpsViscosity::kName) {
    return SpsViscosity{laminar, (c.smagorinsky_cs * d0_m) * (c.smagorinsky_cs * d0_m),
                        (2.0 / 3.0) * c.blin_ci * d0_m * d0_m};
  }
  if (c.name == ArtificialViscosity::kName) return ArtificialViscosity{c.alpha, c0_m_s, h_m, eta2};
  return laminar;
}

TimeIntegrator make_time_integrator(const std::string& name) {
  require_known_name("time_integrator.name", name, known_time_integrators());
  if (name == PredictorCorrector::kName) return PredictorCorrector{};
  return Symplectic{};
}

}  // namespace coflume::sph
