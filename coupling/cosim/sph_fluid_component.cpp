#include "coupling/cosim/sph_fluid_component.hpp"

#include "sph/physics/mdbc_walls.hpp"
#include "sph/probes/depth_integrated_flux.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace coflume::cosim {

sph::ProbeContext probe_context(const sph::Fluid& fluid, double paddle_rest_x_m) {
  return sph::ProbeContext{
      fluid.particles(),
      [&fluid](const sph::Vec2& p, double r, const std::function<void(std::size_t, double)>& visit) {
        fluid.neighbours_of_point(p, r, visit);
      },
      [&fluid](double r) { return fluid.kernel_w(r); },
      fluid.smoothing_length_m(),
      2.0 * fluid.smoothing_length_m(),  // the support of every registered kernel
      fluid.d0_m(),
      fluid.setup().physics.eos.rho0_kg_m3,
      fluid.time_s(),
      fluid.paddle(),
      paddle_rest_x_m,
      sph::lays_wall_layers(fluid.setup().physics.walls.name),
      fluid.setup().physics.gravity_m_s2};
}

namespace {
double gauge_reading(const sph::PaddleSurfaceElevationSpec& gauge, const sph::Fluid& fluid,
                     double rest_x_m) {
  const double eta = sph::evaluate(gauge, probe_context(fluid, rest_x_m));
  if (!std::isfinite(eta))
    throw ComponentError("fluid: the paddle gauge '" + gauge.name + "' found no free surface at t = " +
                         std::to_string(fluid.time_s()) +
                         " s (dry, or the surface is above the domain)");
  return eta;
}
}  // namespace

SphFluidComponentResult make_sph_fluid_component(
    sph::FluidSetup setup, std::optional<sph::PaddleSurfaceElevationSpec> paddle_gauge,
    double paddle_rest_x_m, bool tare, std::optional<double> known_tare_m, bool gauge_flux) {
  sph::Fluid fluid(std::move(setup));
  std::vector<FluidOutput<sph::Fluid>> outputs;
  double tare_m = 0.0;
  if (paddle_gauge) {
    sph::validate(*paddle_gauge);
    if (tare) tare_m = known_tare_m ? *known_tare_m : gauge_reading(*paddle_gauge, fluid, paddle_rest_x_m);  // still water, X = 0
    outputs.push_back({"eta_paddle_m", "m",
                       [gauge = *paddle_gauge, paddle_rest_x_m, tare_m](const sph::Fluid& f) {
                         return gauge_reading(gauge, f, paddle_rest_x_m) - tare_m;
                       }});
    if (gauge_flux) {
      outputs.push_back({"q_paddle_m2_per_s", "m2/s", [gauge = *paddle_gauge, paddle_rest_x_m](const sph::Fluid& f) {
                           const sph::ProbeContext context = probe_context(f, paddle_rest_x_m);
                           return sph::depth_integrated_flux_m2_per_s(context, sph::gauge_x_m(gauge, context),
                                                                      gauge.z_bottom_m, gauge.z_top_m);
                         }});
    }
  } else if (gauge_flux) {
    throw std::invalid_argument("make_sph_fluid_component: a flux at the paddle gauge needs a paddle gauge");
  }
  return {std::make_unique<SphFluidComponent>(std::move(fluid), std::move(outputs), "coflume_sph_fluid"),
          tare_m};
}

}  // namespace coflume::cosim
