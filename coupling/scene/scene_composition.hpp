#pragma once
// A scene built from other scenes and the command line, before the schema reads it:
//   base: other.yaml        (top-level key, a path relative to the file that names it) the scene is
//                           that file's scene with this file's keys merged over it, key by key: a
//                           map merges into the base's map, any other value (a number, a name, a
//                           list) replaces the base's, and a section that chooses another option
//                           (another name, kind, signal, method or filter) replaces the base's
//                           section whole; a base may have a
//                           base (at most 8 deep, no cycle);
//   --set KEY.PATH=VALUE    (flume run / check, repeatable, in order) sets one key after the files,
//                           VALUE read as YAML (a number, a name, [a, b], {k: v}); the path names
//                           map keys only, and missing maps on the way are created. Setting a
//                           section's option key to another option (physics.walls.name=mdbc_walls)
//                           leaves the section that option alone, as a file's section would.
// Every key keeps the file (or the --set) that wrote it, so that an error in the composed scene
// names the file and line where the offending value was written (SceneSources::file_of).

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace coflume::scene {

inline constexpr int kMaxBaseDepth = 8;

// Where each key of a composed scene was written: the key paths of the merge (dotted, as errors
// name them) with their file; a path not recorded belongs to the longest recorded prefix, and
// finally to the top scene file.
class SceneSources {
 public:
  explicit SceneSources(std::string top_file) : top_(std::move(top_file)) {}
  void record(const std::string& key_path, const std::string& file) { by_path_[key_path] = file; }
  const std::string& file_of(const std::string& key_path) const;
  // The label --set values carry (errors give them line 0: no file line wrote them).
  static bool is_setting(const std::string& file) { return file.rfind("--set ", 0) == 0; }
  bool composed() const { return composed_; }
  void mark_composed() { composed_ = true; }

 private:
  std::string top_;
  std::map<std::string, std::string> by_path_;
  bool composed_ = false;
};

// One --set: the dotted key path and the value's YAML text.
struct SceneSetting {
  std::string key_path;
  std::string value;
};
// "physics.kernel.name=wendland_c2" -> {key, value}; throws SceneError("--set", ...) when there is
// no '=', the key is empty, or a path part is empty.
SceneSetting parse_setting(const std::string& text);

// The scene `text` of `file` with its bases merged under it and `settings` over it; records in
// `sources` where each key came from. Throws SceneError naming the file and line for a base that
// cannot be read, is not a scene, or forms a cycle, and for a --set that is not valid YAML or runs
// through a value that is not a map.
YAML::Node compose_scene(const std::string& text, const std::string& file,
                         const std::vector<SceneSetting>& settings, SceneSources& sources);

}  // namespace coflume::scene
