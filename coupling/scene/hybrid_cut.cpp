#include "coupling/scene/hybrid_cut.hpp"

#include "coupling/scene/scene_error.hpp"
#include "coupling/scene/section.hpp"
#include "sph/setup/polygon_geometry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace coflume::scene {

namespace {

[[noreturn]] void fail(const LoadContext& ctx, const YAML::Node& node, const std::string& key, const std::string& expected) {
  throw SceneError(ctx.file_of(key), ctx.line_in_source(node, key), key, expected);
}

// The lowest z at which the vertical line x meets any fill (the bed under the water), if it meets one.
std::optional<double> bed_at(const std::vector<sph::FillRegion>& fills, double x) {
  std::optional<double> low;
  for (const auto& f : fills) {
    const auto& p = f.polygon;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const sph::Vec2& a = p[i];
      const sph::Vec2& b = p[(i + 1) % p.size()];
      if ((a.x() <= x && b.x() >= x) || (b.x() <= x && a.x() >= x)) {
        const double z = a.x() == b.x() ? std::min(a.y(), b.y()) : a.y() + (b.y() - a.y()) * (x - a.x()) / (b.x() - a.x());
        low = low ? std::min(*low, z) : z;
      }
    }
  }
  return low;
}

// Where the bed between from and to, sampled about every d0 (at most 4000 samples), leaves bed0 by
// more than d0/2 or the water ends: the x and the bed there (no bed: no water), or nothing.
struct BedBreak {
  double x_m;
  std::optional<double> bed_m;
};
std::optional<BedBreak> bed_break(const std::vector<sph::FillRegion>& fills, double from, double to, double bed0, double d0) {
  const int samples = static_cast<int>(std::min(4000.0, std::ceil((to - from) / d0)));
  for (int k = 0; k <= samples; ++k) {
    const double x = from + (to - from) * k / std::max(samples, 1);
    const auto bed = bed_at(fills, x);
    if (!bed || std::abs(*bed - bed0) > 0.5 * d0) return BedBreak{x, bed};
  }
  return std::nullopt;
}

// A fill vertex or wall point strictly between from and to, under the still water and more than d0/2
// off the bed: a bar, step or structure there.
bool off_bed_between(const sph::Vec2& p, double from, double to, double still_water_m, double bed0, double d0) {
  return p.x() > from && p.x() < to && p.y() < still_water_m && std::abs(p.y() - bed0) > 0.5 * d0;
}

// Sutherland-Hodgman against the half plane x >= cut.
std::vector<sph::Vec2> clip_polygon(const std::vector<sph::Vec2>& poly, double cut) {
  std::vector<sph::Vec2> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const sph::Vec2& a = poly[i];
    const sph::Vec2& b = poly[(i + 1) % poly.size()];
    const bool a_in = a.x() >= cut, b_in = b.x() >= cut;
    if (a_in) out.push_back(a);
    if (a_in != b_in) out.push_back({cut, a.y() + (b.y() - a.y()) * (cut - a.x()) / (b.x() - a.x())});
  }
  // Drop repeated vertices (a vertex on the cut line appears once).
  out.erase(std::unique(out.begin(), out.end()), out.end());
  if (out.size() > 1 && out.front() == out.back()) out.pop_back();
  return out;
}

// The parts of a polyline with x >= cut, each a polyline of its own.
std::vector<std::vector<sph::Vec2>> clip_polyline(const std::vector<sph::Vec2>& line, double cut) {
  std::vector<std::vector<sph::Vec2>> parts;
  std::vector<sph::Vec2> current;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const sph::Vec2& a = line[i];
    const sph::Vec2& b = line[i + 1];
    const bool a_in = a.x() >= cut, b_in = b.x() >= cut;
    const auto crossing = [&] { return sph::Vec2(cut, a.y() + (b.y() - a.y()) * (cut - a.x()) / (b.x() - a.x())); };
    if (a_in && current.empty()) current.push_back(a);
    if (a_in && b_in) current.push_back(b);
    if (a_in && !b_in) {
      current.push_back(crossing());
      parts.push_back(std::move(current));
      current.clear();
    }
    if (!a_in && b_in) current = {crossing(), b};
  }
  if (current.size() >= 2) parts.push_back(std::move(current));
  for (auto& p : parts) p.erase(std::unique(p.begin(), p.end()), p.end());
  std::erase_if(parts, [](const auto& p) { return p.size() < 2; });
  return parts;
}

bool probe_in_front(const ProbeRequest& p, double interface_x) {
  if (p.kind == "surface_elevation") return p.x_m <= interface_x;  // the far field reaches x_i
  if (p.kind == "point_pressure" || p.kind == "depth_integrated_flux") return p.x_m < interface_x;
  if (p.kind == "run_up") return std::min(p.from_m.x(), p.to_m.x()) < interface_x;
  for (const auto& v : p.region_m)
    if (v.x() < interface_x) return true;
  return false;
}

// The two-signal inlet's sections (wavemaker/two_signal_inlet.hpp): the far one x_s behind the
// interface keeps 2 d of far field before the paddle (whose evanescent modes the separation would
// read), the near one x_s in front of it lies in the domain over the same flat bed (the separation is
// a flat-bed one), and the communication step does not skip its samples.
void check_two_signal_sections(const Scene& s, const LoadContext& ctx, const YAML::Node& root, double bed0) {
  const HybridRequest& h = s.hybrid;
  const YAML::Node hn = root["hybrid"];
  const double d = h.far_depth_m, xs = h.inlet_gauge_distance_m, d0 = s.d0_m;
  const double xi = s.geometry.paddle.rest_x_m + h.interface_x_m;
  if (!(xs + 2.0 * d <= h.interface_x_m))
    fail(ctx, hn["inlet_gauge_distance_m"], "hybrid.inlet_gauge_distance_m",
         fmt::format("expected at most interface_x_m - 2 d = {:g} m for the two-signal inlet (its far section lies "
                     "x_s behind the interface and must keep 2 d = {:g} m from the paddle); got {:g} m",
                     h.interface_x_m - 2.0 * d, 2.0 * d, xs));
  if (!(xi + xs < s.geometry.domain.x_max_m))
    fail(ctx, hn["inlet_gauge_distance_m"], "hybrid.inlet_gauge_distance_m",
         fmt::format("expected the two-signal inlet's near section (x = {:g} m) inside the domain (to x = {:g} m)", xi + xs,
                     s.geometry.domain.x_max_m));
  if (const auto b = bed_break(s.geometry.fills, xi, xi + xs, bed0, d0))
    fail(ctx, hn["inlet_gauge_distance_m"], "hybrid.inlet_gauge_distance_m",
         fmt::format("expected the flat bed (z = {:g} m) under the two-signal inlet's near section, from the interface "
                     "to x = {:g} m: {} at x = {:g} m; move the interface away from the structure or shorten the section "
                     "distance",
                     bed0, xi + xs, b->bed_m ? fmt::format("the bed is at z = {:g} m", *b->bed_m) : std::string("no water"),
                     b->x_m));
  for (const auto& w : s.geometry.walls)
    for (const auto& p : w.points)
      if (off_bed_between(p, xi, xi + xs, s.still_water_level_m, bed0, d0))
        fail(ctx, hn["inlet_gauge_distance_m"], "hybrid.inlet_gauge_distance_m",
             fmt::format("expected no structure between the interface and the two-signal inlet's near section (x = {:g} "
                         "m): wall '{}' has a point at ({:g}, {:g}) m",
                         xi + xs, w.name, p.x(), p.y()));
  wavemaker::TwoSignalInletConfig c;
  try {
    c = two_signal_inlet_config(s);
    const wavemaker::TwoSignalInlet check(c);
  } catch (const std::invalid_argument& e) {
    fail(ctx, hn["inlet"]["two_signal"], "hybrid.inlet.two_signal", e.what());
  }
  if (s.coupling.communication_step == "fixed" && s.coupling.step_s > c.absorber.sample_step_s * (1.0 + 1e-9))
    fail(ctx, root["coupling"]["step_s"], "coupling.step_s",
         fmt::format("expected at most the two-signal inlet's sample step, {:g} s (a longer communication step skips "
                     "its samples); got {:g} s",
                     c.absorber.sample_step_s, s.coupling.step_s));
}

}  // namespace

void cut_for_hybrid(Scene& s, const LoadContext& ctx, const YAML::Node& root) {
  const YAML::Node hn = root["hybrid"];
  HybridRequest& h = s.hybrid;
  if (!s.geometry.paddle.present)
    fail(ctx, root["geometry"], "geometry.paddle", "the hybrid fluid needs a geometry.paddle (the far field's paddle)");
  const double xp = s.geometry.paddle.rest_x_m;
  const double d0 = s.d0_m;
  if (!(xp + h.interface_x_m < s.geometry.domain.x_max_m))
    fail(ctx, hn["interface_x_m"], "hybrid.interface_x_m",
         fmt::format("expected the interface inside the domain: paddle at x = {:g} m, domain to x = {:g} m", xp,
                     s.geometry.domain.x_max_m));
  const long n = std::lround(h.interface_x_m / d0);
  if (n < 1) fail(ctx, hn["interface_x_m"], "hybrid.interface_x_m", fmt::format("expected at least d0 = {:g} m", d0));
  h.interface_x_m = static_cast<double>(n) * d0;
  const double xi = xp + h.interface_x_m;  // the interface in the scene's x

  // The far field is a flat-bed flume: the bed must not move by more than d0/2 between paddle and interface.
  const auto bed0 = bed_at(s.geometry.fills, xp + 0.5 * d0);
  if (!bed0) fail(ctx, root["geometry"]["fills"], "geometry.fills", "the hybrid fluid needs water in front of the paddle");
  if (const auto b = bed_break(s.geometry.fills, xp + 0.5 * d0, xi, *bed0, d0))
    fail(ctx, hn["interface_x_m"], "hybrid.interface_x_m",
         b->bed_m ? fmt::format("expected the interface over the flat bed in front of the paddle (the far field is a "
                                "flat-bed flume): the bed is at z = {:g} m at x = {:g} m, at z = {:g} m at the paddle",
                                *b->bed_m, b->x_m, *bed0)
                  : fmt::format("expected the interface inside the water: no fill at x = {:g} m", b->x_m));
  // Every fill vertex and wall point in front of the interface lies on that bed or above the water: a
  // bar or step narrower than the samples, or a structure drawn as a wall, would be lost to the far field.
  const auto off_bed = [&](const sph::Vec2& p) { return off_bed_between(p, xp, xi, s.still_water_level_m, *bed0, d0); };
  for (std::size_t i = 0; i < s.geometry.fills.size(); ++i)
    for (const auto& p : s.geometry.fills[i].polygon)
      if (off_bed(p))
        fail(ctx, hn["interface_x_m"], "hybrid.interface_x_m",
             fmt::format("expected the interface over the flat bed in front of the paddle: fill '{}' has a vertex at "
                         "({:g}, {:g}) m, off the bed at z = {:g} m", s.geometry.fills[i].name, p.x(), p.y(), *bed0));
  for (const auto& w : s.geometry.walls)
    for (const auto& p : w.points)
      if (off_bed(p))
        fail(ctx, hn["interface_x_m"], "hybrid.interface_x_m",
             fmt::format("expected no structure in front of the interface (the far field is a flat-bed flume): wall "
                         "'{}' has a point at ({:g}, {:g}) m, off the bed at z = {:g} m", w.name, p.x(), p.y(), *bed0));
  h.far_depth_m = s.still_water_level_m - *bed0;
  if (!(h.far_depth_m > 0.0))
    fail(ctx, root["still_water_level_m"], "still_water_level_m", "expected the still water above the bed at the paddle");
  // The far field's two modal flumes, before anything is allocated: the face model grows with the end
  // time (linear_far_field.hpp), about 110 bytes a mode.
  const double kappa_max = h.modes_per_depth / h.far_depth_m;
  const double face_m = wavemaker::face_model_length_m(h.far_depth_m, s.end_time_s, s.physics.gravity_m_s2);
  const double modes = std::ceil(kappa_max * face_m / std::numbers::pi) + std::ceil(kappa_max * h.interface_x_m / std::numbers::pi);
  if (!(modes <= kMaxFarFieldModes))
    fail(ctx, root["end_time_s"], "end_time_s",
         fmt::format("expected an end time the hybrid far field can hold: {:.3g} modes for end_time_s = {:g} s (the face model is "
                     "{:.3g} m long, 0.5 sqrt(g d) t_end + 10 d, at hybrid.modes_per_depth = {:g}); at most {:g}",
                     modes, s.end_time_s, face_m, h.modes_per_depth, kMaxFarFieldModes));

  // Probes: the absorption gauge and the elevations in front of the interface go to the far field.
  const ProbeRequest* gauge = find_absorption_gauge(s.probes);
  std::vector<ProbeRequest> near;
  h.far_probes.clear();
  if (gauge) h.far_probes.push_back(*gauge);
  for (std::size_t i = 0; i < s.probes.size(); ++i) {
    const ProbeRequest& p = s.probes[i];
    const std::string key = fmt::format("probes[{}]", i);
    if (&p == gauge) continue;
    if (p.kind == "paddle_surface_elevation")
      fail(ctx, root["probes"][i]["kind"], key + ".kind",
           "the hybrid fluid's far field has one paddle gauge (the first paddle_surface_elevation); got a second");
    if (p.name == "inlet_gauge")
      fail(ctx, root["probes"][i]["name"], key + ".name", "a name other than inlet_gauge (the hybrid inlet's own gauge)");
    if (!probe_in_front(p, xi)) {
      near.push_back(p);
    } else if (p.kind == "surface_elevation") {
      for (const char* own : {"paddle_gauge", "incident", "returned", "inlet"})
        if (p.name == own)
          fail(ctx, root["probes"][i]["name"], key + ".name",
               fmt::format("a far-field probe name other than '{}' (the interface's own eta_{}_m)", own, own));
      ProbeRequest far = p;
      far.x_m = p.x_m - xp;
      if (far.x_m < 0.0)
        fail(ctx, root["probes"][i]["x_m"], key + ".x_m", "expected a probe in front of the paddle (x_m >= rest_x_m)");
      h.far_probes.push_back(far);
    } else {
      fail(ctx, root["probes"][i], key,
           fmt::format("a probe behind the interface (x >= {:g} m): in front of it the far field is linear and has "
                       "only surface_elevation probes; got {} there",
                       xi, p.kind));
    }
  }
  if (gauge && !(gauge->offset_m <= h.interface_x_m))
    fail(ctx, hn["interface_x_m"], "hybrid.interface_x_m",
         fmt::format("expected the paddle's absorption gauge '{}' ({:g} m in front of it) in the far field, before the "
                     "interface",
                     gauge->name, gauge->offset_m));
  const bool two_signal = h.inlet.absorber == "two_signal";
  if (h.inlet_gauge_distance_m == 0.0)
    h.inlet_gauge_distance_m = two_signal ? 5.0 * h.far_depth_m : gauge ? gauge->offset_m : 0.0;
  if (!(h.inlet_gauge_distance_m < h.interface_x_m))
    fail(ctx, hn["inlet_gauge_distance_m"], "hybrid.inlet_gauge_distance_m",
         fmt::format("expected less than interface_x_m = {:g} m", h.interface_x_m));
  if (two_signal) {
    check_two_signal_sections(s, ctx, root, *bed0);
  } else {
    // The inlet's absorber as the interface will build it: its own checks, here, so that `flume check`
    // refuses what the run would.
    try {
      const wavemaker::PistonController check(
          wavemaker::inlet_controller_config(inlet_controller_request(h.inlet), far_field_config(s)));
    } catch (const std::invalid_argument& e) {
      fail(ctx, hn["inlet"], "hybrid.inlet", e.what());
    }
  }
  ProbeRequest inlet;
  inlet.name = "inlet_gauge";
  inlet.kind = "paddle_surface_elevation";
  inlet.offset_m = h.inlet_gauge_distance_m;
  near.insert(near.begin(), inlet);
  s.probes = std::move(near);

  // The geometry: the whole flume's lattice, the paddle at the interface, what lies behind it kept.
  h.whole_geometry = s.geometry;
  sph::Geometry& g = s.geometry;
  if (!g.lattice_origin_m) g.lattice_origin_m = sph::Vec2(g.domain.x_min_m, g.domain.z_min_m);
  double wall_min_x = xp;
  for (const auto& w : g.walls)
    for (const auto& p : w.points) wall_min_x = std::min(wall_min_x, p.x());
  const double wall_cut = xi - (xp - wall_min_x);
  std::vector<sph::WallPolyline> walls;
  for (const auto& w : g.walls) {
    const auto parts = clip_polyline(w.points, wall_cut);
    for (std::size_t k = 0; k < parts.size(); ++k) {
      const std::string name = k == 0 ? w.name : fmt::format("{}_{}", w.name, k + 1);
      if (k > 0 && std::any_of(g.walls.begin(), g.walls.end(), [&](const auto& o) { return o.name == name; }))
        fail(ctx, root["geometry"]["walls"], "geometry.walls",
             fmt::format("wall names the cut at the interface can give its parts: wall '{}' falls into parts and "
                         "'{}' is taken", w.name, name));
      walls.push_back({name, parts[k]});
    }
  }
  g.walls = std::move(walls);
  for (std::size_t i = 0; i < s.physics.density.near_structures.size(); ++i) {
    const std::string& n = s.physics.density.near_structures[i];
    if (std::none_of(g.walls.begin(), g.walls.end(), [&](const auto& w) { return w.name == n; }))
      fail(ctx, root["physics"]["density"]["near_structures"][i], fmt::format("physics.density.near_structures[{}]", i),
           fmt::format("a wall the SPH near field keeps; '{}' lies wholly in front of the interface", n));
  }
  std::vector<sph::FillRegion> fills;
  for (const auto& f : g.fills) {
    auto poly = clip_polygon(f.polygon, xi);
    // A sliver (collinear points on the cut line) holds no lattice point: left out.
    if (std::abs(sph::signed_area(poly)) >= 0.25 * d0 * d0) fills.push_back({f.name, std::move(poly), f.fill_level_m});
  }
  if (fills.empty()) fail(ctx, hn["interface_x_m"], "hybrid.interface_x_m", "expected water behind the interface");
  g.fills = std::move(fills);
  g.domain.x_min_m += h.interface_x_m;
  g.paddle.rest_x_m = xi;
}

wavemaker::LinearFarFieldConfig far_field_config(const Scene& s) {
  const HybridRequest& h = s.hybrid;
  return {.depth_m = h.far_depth_m, .interface_x_m = h.interface_x_m, .modes_per_depth = h.modes_per_depth,
          .valid_until_s = s.end_time_s, .inlet_gauge_distance_m = h.inlet_gauge_distance_m,
          .gravity_m_per_s2 = s.physics.gravity_m_s2};
}

wavemaker::PistonControllerConfig inlet_controller_request(const HybridInletRequest& inlet) {
  wavemaker::PistonControllerConfig c;
  c.absorption = inlet.absorption;
  c.drift = inlet.drift;
  c.solver = inlet.solver;
  return c;
}

wavemaker::TwoSignalInletConfig two_signal_inlet_config(const Scene& s) {
  const HybridRequest& h = s.hybrid;
  const TwoSignalInletRequest& r = h.inlet.two_signal;
  wavemaker::TwoSignalInletConfig c;
  c.absorber.sample_step_s = r.sample_step_s;
  c.absorber.kernel_duration_s = r.kernel_duration_s;
  c.absorber.full_response_kh = r.full_response_kh;
  c.absorber.taper_ratio = r.taper_ratio;
  c.drift = r.drift;
  return wavemaker::two_signal_inlet_config(c, far_field_config(s));
}

Scene whole_flume_scene(const Scene& hybrid) {
  Scene whole = hybrid;
  whole.fluid = "sph";
  whole.geometry = hybrid.hybrid.whole_geometry;
  whole.probes.clear();
  return whole;
}

}  // namespace coflume::scene
