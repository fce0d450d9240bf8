// libFuzzer target for the whole load path of `flume check`: a byte string is loaded as a scene
// (coflume::scene::load_scene_text), held to the particle and memory estimate with a cap of
// kParticleCap particles (coupling/scene/memory_limit.hpp), and its initial state is built
// (build_fluid_setup: lattice, walls, paddle, hydrostatic densities). Each stage must either pass
// or throw scene::SceneError; any other exception, a crash, a hang or a sanitizer report is a bug.
// A built state must keep the estimate's promise: no more fluid particles than its bound, no more
// boundary particles than its count, every particle inside the domain with a finite density.
#include "coupling/scene/memory_limit.hpp"
#include "coupling/scene/scene.hpp"
#include "coupling/scene/scene_error.hpp"
#include "sph/setup/particle_estimate.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace {

constexpr const char* kFileLabel = "fuzz.yaml";
// Small enough that a build takes milliseconds under ASan; the memory limit is set to what this
// many particles take, so the estimate's refusal is exercised on every input above it.
constexpr double kParticleCap = 20000.0;

[[noreturn]] void report_bug(const char* what) {
  std::fprintf(stderr, "scene_build_fuzzer: %s\n", what);
  std::abort();  // libFuzzer saves the input as a crash
}

void check_built_state(const coflume::scene::Scene& s, const coflume::sph::ParticleEstimate& e,
                       const coflume::sph::FluidSetup& setup) {
  double fluid = 0.0, boundary = 0.0;
  const auto& d = setup.domain;
  for (const auto& p : setup.particles) {
    (p.role == coflume::sph::ParticleRole::fluid ? fluid : boundary) += 1.0;
    if (!(p.position.x() >= d.x_min_m && p.position.x() <= d.x_max_m && p.position.y() >= d.z_min_m &&
          p.position.y() <= d.z_max_m))
      report_bug("a built particle lies outside the domain");
    if (!std::isfinite(p.density_kg_m3) || !(p.density_kg_m3 > 0.0)) report_bug("a built particle has a bad density");
  }
  if (fluid > e.fluid) report_bug("more fluid particles than the estimate's bound");
  if (boundary > e.boundary) report_bug("more boundary particles than the estimate's count");
  if (s.fluid == "sph" && fluid == 0.0) report_bug("a built state without fluid");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const coflume::scene::Scene s = coflume::scene::load_scene_text(text, kFileLabel);
    if (s.fluid != "sph") return 0;
    coflume::scene::check_scene_fits(s, {coflume::sph::kBaseBytes + coflume::sph::kPeakBytesPerParticle * kParticleCap,
                                         "the fuzzer's particle cap"});
    // Passed the check, so the geometry is one the estimate accepts.
    const coflume::sph::ParticleEstimate e = coflume::sph::estimate_particles(s.geometry, s.d0_m, s.physics);
    check_built_state(s, e, coflume::scene::build_fluid_setup(s));
  } catch (const coflume::scene::SceneError& e) {
    if (e.file() != kFileLabel || e.expected().empty() || e.line() < 0)
      report_bug("SceneError without file label, expectation or a valid line");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scene_build_fuzzer: exception other than SceneError: %s\n", e.what());
    std::abort();
  }
  return 0;
}
