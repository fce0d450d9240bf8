#pragma once
// The hybrid fluid's cut (docs/coupling.md, Hybrid fluid): a scene drawn as the whole flume becomes the
// SPH near field behind the interface and the linear far field in front of it.

#include "coupling/scene/scene.hpp"
#include "wavemaker/linear_far_field.hpp"
#include "wavemaker/two_signal_inlet.hpp"

namespace coflume::scene {

struct LoadContext;

// The most modes the hybrid far field may have, far field and face model together (about 1.1 GB):
// at depth 0.325 m and 80 modes per depth, a face model for about 39 h of simulated time.
inline constexpr double kMaxFarFieldModes = 1e7;

// For fluid: hybrid, after the scene is assembled from the whole flume. Rounds hybrid.interface_x_m to
// whole d0; checks that the bed is flat from the paddle to the interface (far_depth_m is the still
// water over it) and that the far field's modes fit kMaxFarFieldModes; moves the absorption gauge and the surface elevations in front of the interface to
// hybrid.far_probes (x from the paddle's rest position) and refuses any other probe there; puts the
// inlet's gauge, "inlet_gauge", first among the near field's probes; and cuts the geometry: the paddle
// moves to the interface, the fills keep x >= the interface, the walls keep as much behind it as
// the whole flume has behind its paddle, and the lattice stays the whole flume's. The whole flume is
// kept in hybrid.whole_geometry. For the two-signal inlet the section distance defaults to 5 d and must
// leave 2 d of far field behind its far section, the bed must stay flat under its near section, and a
// fixed communication step must not exceed its sample step. Throws SceneError naming the key.
void cut_for_hybrid(Scene& scene, const LoadContext& ctx, const YAML::Node& root);

// What a cut hybrid scene asks of the interface (coupling/cosim/interface_component.hpp): its far field
// (depth, interface, modes, valid until the end time, inlet gauge, gravity) and the inlet controller's
// absorption, drift and solver (wavemaker::inlet_controller_config adds the rest).
wavemaker::LinearFarFieldConfig far_field_config(const Scene& hybrid);
wavemaker::PistonControllerConfig inlet_controller_request(const HybridInletRequest& inlet);
// The two-signal inlet's configuration for hybrid.inlet.absorber two_signal: the far depth, the section
// distance hybrid.inlet_gauge_distance_m, the scene's gravity, the depth-scaled defaults for 0.
wavemaker::TwoSignalInletConfig two_signal_inlet_config(const Scene& hybrid);

// The same scene as the whole flume in SPH (fluid sph, the whole geometry and probes): what the
// hybrid saves is measured against it (flume check).
Scene whole_flume_scene(const Scene& hybrid);

}  // namespace coflume::scene
