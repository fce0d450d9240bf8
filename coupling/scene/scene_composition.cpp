#include "coupling/scene/scene_composition.hpp"

#include "coupling/scene/scene.hpp"
#include "coupling/scene/scene_error.hpp"
#include "coupling/scene/section.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>
#include <array>
#include <filesystem>

namespace coflume::scene {

namespace {

namespace fs = std::filesystem;

YAML::Node parse(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw SceneError(file, e.mark.line + 1, "", "not valid YAML: " + e.msg);
  }
}

// The keys with which a section chooses its option in the schema (coupling/scene/scene_schema.cpp:
// physics sections' `name`, a probe's `kind`, generation's `signal`, drift's and the solver's
// `method`, absorption's `filter`); the options' other keys apply to that option only. Not every
// selector of the schema (Section::selector): physics' `pair_arithmetic`, coupling's
// `communication_step` and the scene's own `fluid` choose a mode, not an option whose keys are its
// own, and a variant changing one of them keeps the rest of its section.
constexpr std::array<const char*, 5> kOptionKeys{"name", "kind", "signal", "method", "filter"};

// A section that chooses another option than the base's section replaces it whole: the base's other
// keys belong to its option (delta of delta_sph, period_s of a regular signal).
bool chooses_another_option(const YAML::Node& base, const YAML::Node& over) {
  return std::any_of(kOptionKeys.begin(), kOptionKeys.end(), [&](const char* key) {
    const YAML::Node a = base[key], b = over[key];
    return a && b && a.IsScalar() && b.IsScalar() && a.Scalar() != b.Scalar();
  });
}

// A mapping's key as text; a list or mapping used as a key is refused where it stands.
std::string key_name(const YAML::Node& key, const std::string& path, const std::string& file) {
  if (!key.IsScalar())
    throw SceneError(file, line_of(key), path, "expected a key name, got a list or mapping used as a key");
  return key.Scalar();
}

// src's keys over dst's, recording src's file for every key it writes.
void merge(YAML::Node dst, const YAML::Node& src, const std::string& path, const std::string& file,
           SceneSources& sources) {
  for (const auto& entry : src) {
    const std::string key = key_name(entry.first, path, file);
    const std::string at = join_path(path, key);
    YAML::Node existing = dst[key];
    if (existing.IsMap() && entry.second.IsMap() && !chooses_another_option(existing, entry.second)) {
      merge(existing, entry.second, at, file, sources);
    } else {
      // The file's own key node, so that an error about the key (unknown, say) has its line.
      dst.remove(key);
      dst.force_insert(entry.first, entry.second);
      sources.record(at, file);
    }
  }
}

void record_keys(const YAML::Node& root, const std::string& file, SceneSources& sources) {
  for (const auto& entry : root) sources.record(key_name(entry.first, "", file), file);
}

YAML::Node compose_file(const std::string& text, const std::string& file, SceneSources& sources,
                        std::vector<std::string>& chain) {
  YAML::Node root = parse(text, file);
  if (!root.IsMap()) return root;   // the schema says what a scene is
  const YAML::Node base_key = root["base"];
  if (!base_key) {
    record_keys(root, file, sources);
    return root;
  }
  if (!base_key.IsScalar() || base_key.Scalar().empty())
    throw SceneError(file, line_of(base_key), "base", "expected the path of a scene file to build on");
  const fs::path named(base_key.Scalar());
  const fs::path base_path = named.is_absolute() ? named : fs::path(file).parent_path() / named;
  const std::string base_file = base_path.lexically_normal().string();
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(base_path, ec);
  const std::string identity = ec ? base_file : canonical.string();
  if (std::find(chain.begin(), chain.end(), identity) != chain.end())
    throw SceneError(file, line_of(base_key), "base", fmt::format("'{}' builds on itself (a cycle of bases)", base_file));
  if (static_cast<int>(chain.size()) > kMaxBaseDepth)
    throw SceneError(file, line_of(base_key), "base", fmt::format("expected at most {} bases in a chain", kMaxBaseDepth));
  std::string base_text;
  try {
    base_text = read_scene_file(base_file);
  } catch (const SceneError& e) {
    throw SceneError(file, line_of(base_key), "base", fmt::format("cannot use '{}': {}", base_file, e.expected()));
  }
  chain.push_back(identity);
  YAML::Node base = compose_file(base_text, base_file, sources, chain);
  chain.pop_back();
  if (!base.IsMap()) throw SceneError(base_file, 1, "", "expected a scene (a map of keys), as a base");
  root.remove("base");
  merge(base, root, "", file, sources);
  sources.mark_composed();
  return base;
}

}  // namespace

const std::string& SceneSources::file_of(const std::string& key_path) const {
  std::string p = key_path;
  for (;;) {
    if (const auto it = by_path_.find(p); it != by_path_.end()) return it->second;
    const std::size_t cut = p.find_last_of(".[");
    if (cut == std::string::npos) return top_;
    p.resize(cut);
  }
}

SceneSetting parse_setting(const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError("--set", 0, text, "expected KEY.PATH=VALUE, e.g. physics.kernel.name=wendland_c2");
  SceneSetting s{text.substr(0, eq), text.substr(eq + 1)};
  std::size_t from = 0;
  for (;;) {
    const std::size_t dot = s.key_path.find('.', from);
    const std::size_t end = dot == std::string::npos ? s.key_path.size() : dot;
    if (end == from)
      throw SceneError("--set", 0, s.key_path, "expected a dotted key path of map keys (an empty part)");
    if (dot == std::string::npos) break;
    from = dot + 1;
  }
  return s;
}

YAML::Node compose_scene(const std::string& text, const std::string& file,
                         const std::vector<SceneSetting>& settings, SceneSources& sources) {
  std::vector<std::string> chain;
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(fs::path(file), ec);
  chain.push_back(ec ? file : canonical.string());
  YAML::Node root = compose_file(text, file, sources, chain);
  for (const SceneSetting& s : settings) {
    const std::string label = "--set " + s.key_path;
    YAML::Node value;
    try {
      value = YAML::Load(s.value);
    } catch (const YAML::ParserException& e) {
      throw SceneError(label, 0, s.key_path, "expected a YAML value after '=': " + e.msg);
    }
    if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) throw SceneError(label, 0, s.key_path, "the scene is not a map of keys");
    YAML::Node at = root;
    std::string path;
    std::size_t from = 0;
    for (;;) {
      const std::size_t dot = s.key_path.find('.', from);
      const std::string part = s.key_path.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
      path = join_path(path, part);
      if (dot == std::string::npos) {
        // Another option for a section: the section is that option alone, by the rule that replaces
        // a base's section (the old option's keys are not the new one's). Not at the top level,
        // whose `name` is the scene's.
        YAML::Node chosen(YAML::NodeType::Map);
        chosen[part] = value;
        if (from > 0 && chooses_another_option(at, chosen)) {
          std::vector<YAML::Node> keys;
          for (const auto& entry : at) keys.push_back(entry.first);
          for (const YAML::Node& k : keys) at.remove(k);
        }
        at[part] = value;
        break;
      }
      YAML::Node next = at[part];
      if (!next.IsDefined() || next.IsNull()) {
        at[part] = YAML::Node(YAML::NodeType::Map);
        next.reset(at[part]);
      } else if (!next.IsMap()) {
        throw SceneError(label, 0, s.key_path, fmt::format("'{}' is not a map of keys (it holds a value)", path));
      }
      at.reset(next);   // rebinds (Node's operator= would assign into the node it refers to)
      from = dot + 1;
    }
    sources.record(s.key_path, label);
    sources.mark_composed();
  }
  return root;
}

}  // namespace coflume::scene
