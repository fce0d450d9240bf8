#include "sph/setup/boundary_particles.hpp"
#include "sph/setup/fluid_lattice.hpp"
#include "sph/setup/geometry.hpp"
#include "sph/setup/hydrostatic_density.hpp"

#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace coflume::sph {
namespace {

// SeedParticle::structure is a uint16 index into structure_names.
constexpr std::size_t max_structures = std::numeric_limits<std::uint16_t>::max();
constexpr const char* paddle_structure_name = "paddle";

void require_positive(double value, const char* name) {
  if (!(value > 0.0)) {
    std::ostringstream message;
    message << name << " must be > 0, got " << value;
    throw std::invalid_argument(message.str());
  }
}

void validate_inputs(const Geometry& geometry, const FluidSetup& setup) {
  const Domain& d = geometry.domain;
  if (!(d.x_max_m > d.x_min_m) || !(d.z_max_m > d.z_min_m)) {
    throw std::invalid_argument("domain: x_max_m > x_min_m and z_max_m > z_min_m expected");
  }
  require_positive(setup.d0_m, "d0_m");
  require_positive(setup.physics.walls.spacing_coef, "physics.walls.spacing_coef");
  if (setup.physics.walls.layers < 1) {
    throw std::invalid_argument("physics.walls.layers must be >= 1, got " + std::to_string(setup.physics.walls.layers));
  }
  require_positive(setup.physics.eos.gamma, "physics.eos.gamma");
  require_positive(setup.physics.eos.c0_coef, "physics.eos.c0_coef");
  require_positive(setup.physics.eos.depth_ref_m, "physics.eos.depth_ref_m");
  require_positive(setup.physics.eos.rho0_kg_m3, "physics.eos.rho0_kg_m3");
  require_positive(setup.physics.gravity_m_s2, "physics.gravity_m_s2");
  if (geometry.lattice_origin_m && !geometry.lattice_origin_m->allFinite()) {
    throw std::invalid_argument("lattice_origin_m must be finite");
  }
  if (!(geometry.wall_clearance_coef >= 0.0)) {
    throw std::invalid_argument("wall_clearance_coef must be >= 0");
  }
  if (geometry.walls.size() + (geometry.paddle.present ? 1 : 0) > max_structures) {
    throw std::invalid_argument("too many walls: at most " + std::to_string(max_structures) + " structures");
  }
  for (const WallPolyline& wall : geometry.walls) validate_wall(wall);
  for (const FillRegion& fill : geometry.fills) {
    if (fill.polygon.size() < 3) {
      throw std::invalid_argument("fill '" + fill.name + "': needs at least 3 polygon vertices, got " +
                                  std::to_string(fill.polygon.size()));
    }
  }
  if (geometry.fills.empty()) throw std::invalid_argument("geometry: no fill region, so no fluid");
}

bool inside_domain(const Vec2& p, const Domain& d) {
  return p.x() >= d.x_min_m && p.x() <= d.x_max_m && p.y() >= d.z_min_m && p.y() <= d.z_max_m;
}

std::string describe_outside(const std::string& what, const Vec2& p, const Domain& d) {
  std::ostringstream message;
  message << what << " at (" << p.x() << ", " << p.y() << ") m lies outside the domain [" << d.x_min_m << ", "
          << d.x_max_m << "] x [" << d.z_min_m << ", " << d.z_max_m << "] m";
  return message.str();
}

void check_boundary_inside(const std::vector<SeedParticle>& particles, std::size_t from, const std::string& what,
                           const Domain& d) {
  for (std::size_t k = from; k < particles.size(); ++k) {
    if (!inside_domain(particles[k].position, d)) {
      throw std::invalid_argument(describe_outside(what + ": boundary particle", particles[k].position, d));
    }
  }
}

}  // namespace

void build_initial_state(const Geometry& drawn, FluidSetup& setup) {
  validate_inputs(drawn, setup);
  // The walls as laid: vertices closer than the boundary spacing merged (resampled_wall).
  Geometry geometry = drawn;
  for (WallPolyline& wall : geometry.walls) wall = resampled_wall(wall, setup.physics.walls.spacing_coef * setup.d0_m);
  const Domain& domain = geometry.domain;
  const double d0 = setup.d0_m;
  const EquationOfState& eos = setup.physics.eos;
  const double g = setup.physics.gravity_m_s2;
  const double spacing_m = setup.physics.walls.spacing_coef * d0;
  const int layers = boundary_layers(setup.physics, d0);
  const double first_offset_m = first_layer_offset_m(setup.physics, d0);

  LatticeRules rules;
  rules.origin_m = geometry.lattice_origin_m.value_or(Vec2(domain.x_min_m, domain.z_min_m));
  rules.d0_m = d0;
  rules.clearance_m = geometry.wall_clearance_coef * d0;
  for (const WallPolyline& wall : geometry.walls) {
    for (std::size_t k = 0; k + 1 < wall.points.size(); ++k) rules.solids.push_back({wall.points[k], wall.points[k + 1]});
  }
  if (geometry.paddle.present) {
    rules.solids.push_back({Vec2(geometry.paddle.rest_x_m, geometry.paddle.z_bottom_m),
                            Vec2(geometry.paddle.rest_x_m, geometry.paddle.z_top_m)});
  }

  std::vector<SeedParticle> particles;
  LatticeIndexSet taken;
  for (const FillRegion& fill : geometry.fills) {
    std::vector<Vec2> positions;
    if (append_fill_lattice(fill, rules, taken, positions) == 0) {
      throw std::invalid_argument("fill '" + fill.name +
                                  "' gives no fluid particle (empty below its fill_level_m, within the wall "
                                  "clearance, or already covered by an earlier fill)");
    }
    for (const Vec2& position : positions) {
      if (!inside_domain(position, domain)) {
        throw std::invalid_argument(describe_outside("fill '" + fill.name + "': fluid particle", position, domain));
      }
      SeedParticle particle;
      particle.position = position;
      particle.role = ParticleRole::fluid;
      particle.density_kg_m3 = hydrostatic_density_kg_m3(fill.fill_level_m - position.y(), eos, g);
      particles.push_back(particle);
    }
  }

  std::vector<std::string> names;
  // Adami walls lay their layers a kernel support deep: those that poke out of a thinner wall go.
  const bool drop_poking = first_offset_m > 0.0;
  const std::size_t first_boundary = particles.size();
  std::vector<double> depths;
  std::vector<double>* depths_out = drop_poking ? &depths : nullptr;
  for (const WallPolyline& wall : geometry.walls) {
    const std::size_t first = particles.size();
    const auto structure = static_cast<std::uint16_t>(names.size());
    append_wall_particles(wall, spacing_m, layers, d0, first_offset_m, eos.rho0_kg_m3, structure, particles,
                          depths_out);
    check_boundary_inside(particles, first, "wall '" + wall.name + "'", domain);
    names.push_back(wall.name);
  }
  if (geometry.paddle.present) {
    const std::size_t first = particles.size();
    const auto structure = static_cast<std::uint16_t>(names.size());
    append_paddle_particles(geometry.paddle, spacing_m, layers, d0, first_offset_m, eos.rho0_kg_m3, structure,
                            particles, depths_out);
    check_boundary_inside(particles, first, "paddle", domain);
    names.emplace_back(paddle_structure_name);
  }
  if (drop_poking) drop_layers_poking_out(rules.solids, first_boundary, depths, d0, particles);

  setup.domain = domain;
  setup.structure_names = std::move(names);
  setup.particles = std::move(particles);
}

}  // namespace coflume::sph
