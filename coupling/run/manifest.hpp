#pragma once
// The run manifest (manifest.json): what produced a result — version, scene, active physics,
// particle counts — and what it cost — wall time, steps, mean dt, throughput. Rewritten atomically,
// so it is always complete; `status` says whether the run is running, completed or failed.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace coflume::run {

void write_manifest(const std::filesystem::path& dir, const nlohmann::json& manifest);

// The JSON text of j (indent < 0: one line). A string that is not UTF-8 (a path or an error message
// quoting input bytes) is written with U+FFFD in place of its bad bytes instead of failing the write.
std::string json_text(const nlohmann::json& j, int indent = -1);

// The machine a run (or a resumed part of it) ran on: CPU model, the SIMD lanes the SPH loops use
// and the logical cores. These VMs differ 2-3x in speed, so a wall time means little without it.
nlohmann::json machine_description();

}  // namespace coflume::run
