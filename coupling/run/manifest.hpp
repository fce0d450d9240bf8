#pragma once
// The run manifest (manifest.json): what produced a result — version, scene, active physics,
// particle counts — and what it cost — wall time, steps, mean dt, throughput. Rewritten atomically,
// so it is always complete; `status` says whether the run is running, completed or failed.

#include <nlohmann/json.hpp>

#include <filesystem>

namespace coflume::run {

void write_manifest(const std::filesystem::path& dir, const nlohmann::json& manifest);

// The machine a run (or a resumed part of it) ran on: CPU model, the SIMD lanes the SPH loops use
// and the logical cores. These VMs differ 2-3x in speed, so a wall time means little without it.
nlohmann::json machine_description();

}  // namespace coflume::run
