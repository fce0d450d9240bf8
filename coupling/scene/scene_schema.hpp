#pragma once
// The scene schema: every key of a scene declared once (scene_schema.cpp).

#include "coupling/scene/scene.hpp"
#include "coupling/scene/section.hpp"

#include <optional>

namespace coflume::scene {

// The geometry as written in the scene (the paddle is optional there).
struct GeometryInput {
  std::vector<sph::WallPolyline> walls;
  std::optional<sph::PaddleSpec> paddle;
  std::vector<sph::FillRegion> fills;
  double wall_clearance_coef = 0.5;
  std::optional<sph::Vec2> lattice_origin_m;
};

// The scene as written, before the geometry is folded into sph::Geometry.
struct SceneInput {
  std::string name, description, fluid;
  double end_time_s = 0.0, d0_m = 0.0, still_water_level_m = 0.0;
  sph::Domain domain;
  GeometryInput geometry;
  LinearFlumeRequest linear;
  HybridRequest hybrid;
  sph::PhysicsConfig physics;
  std::vector<ProbeRequest> probes;
  OutputRequest output;
  std::optional<wavemaker::PistonControllerConfig> controller;
  std::optional<ControllerFmuRequest> controller_fmu;
  CouplingRequest coupling;
};

const Section<SceneInput>& scene_schema();

}  // namespace coflume::scene
