#pragma once
// The scene schema engine. Every scene key is declared once, in coupling/scene/scene_schema.cpp,
// with its unit, default, bounds and description; from that one declaration come the loading into
// the plain config structs, the validation (unknown key, wrong type, out of bounds, missing) and the
// generated reference docs/scene_format.md. Errors are SceneError: file, line, dotted key, expectation.
//
// A Section<T> binds keys of one YAML mapping to members of T. A section may have a selector key
// (`name` of a physics option, `kind` of a probe) whose value decides which of the other keys apply:
// a key declared with `applies_to = {"artificial_viscosity"}` is refused for any other choice.

#include "coupling/scene/scene_error.hpp"

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <optional>
#include <type_traits>
#include <string>
#include <string_view>
#include <vector>

namespace coflume::scene {

using Vec2 = Eigen::Vector2d;

// Closed or open interval for a number; both ends optional.
struct Bounds {
  std::optional<double> min, max;
  bool min_open = false, max_open = false;

  static Bounds positive() { return {0.0, std::nullopt, true, false}; }
  static Bounds non_negative() { return {0.0, std::nullopt, false, false}; }
  static Bounds closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Bounds open_closed(double lo, double hi) { return {lo, hi, true, false}; }
  static Bounds at_least(double lo) { return {lo, std::nullopt, false, false}; }
  static Bounds none() { return {}; }

  bool contains(double v) const;
  std::string text() const;  // e.g. "(0, 1]", "> 0", "any"
};

// The most a scene may hold once YAML aliases are expanded: every value the schema reads (a number,
// a name, a flag) counts, and every vertex of a wall, fill or probe polygon. An alias repeats what it
// names without costing bytes in the file, so the file-size bound alone cannot stop a scene that
// expands to millions of points.
inline constexpr std::size_t kMaxSceneValues = 1'000'000;
inline constexpr std::size_t kMaxSceneVertices = 100'000;

class SceneSources;   // coupling/scene/scene_composition.hpp

// What a load needs to report an error, and what it has read so far (the bounds above).
struct LoadContext {
  std::string file;
  mutable std::size_t values_read = 0;
  mutable std::size_t vertices_read = 0;
  // A composed scene (a base, --set): where each key was written; null for a single file.
  const SceneSources* sources = nullptr;
  // The error at `at`, named by the file that wrote key_path and the node's line there (line 0 for
  // a --set value).
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key_path,
                         const std::string& expected) const;
  // The file that wrote key_path (`file` for a single-file scene).
  const std::string& file_of(const std::string& key_path) const;
  // The line of `at` in that file (0 for a --set value).
  int line_in_source(const YAML::Node& at, const std::string& key_path) const;
  // Counts one value read at `at`; fails past kMaxSceneValues.
  void count_value(const YAML::Node& at, const std::string& key_path) const;
};

int line_of(const YAML::Node& node);  // 1-based, 0 when the node has no position or is absent
std::string join_path(const std::string& path, const std::string& key);
std::string join_names(const std::vector<std::string>& names);  // "a, b, c"

// Scalar readers shared by all sections (they fail through ctx with the unit in the message).
double read_real(const YAML::Node& n, const LoadContext& ctx, const std::string& path,
                 const std::string& unit, const Bounds& bounds);
int read_integer(const YAML::Node& n, const LoadContext& ctx, const std::string& path,
                 const Bounds& bounds);
// A name or option (one line) and prose (a description: line breaks and tabs allowed). Both must be
// valid UTF-8 without other control characters.
std::string read_text(const YAML::Node& n, const LoadContext& ctx, const std::string& path);
std::string read_prose(const YAML::Node& n, const LoadContext& ctx, const std::string& path);
// The offset of the first byte of s that starts no valid UTF-8 character (RFC 3629: no overlong
// forms, no surrogates, at most U+10FFFF), std::string_view::npos when s is valid.
std::size_t utf8_error_at(std::string_view s);
bool read_flag(const YAML::Node& n, const LoadContext& ctx, const std::string& path);
Vec2 read_point(const YAML::Node& n, const LoadContext& ctx, const std::string& path,
                const std::string& unit);
std::vector<Vec2> read_points(const YAML::Node& n, const LoadContext& ctx, const std::string& path,
                              const std::string& unit, std::size_t min_count);
std::vector<std::string> read_names(const YAML::Node& n, const LoadContext& ctx,
                                    const std::string& path);

// One row of the generated reference.
struct ParamDoc {
  std::string key, type, unit, default_text, bounds_text, applies_to, description;
};
std::string markdown_table(const std::string& heading, const std::string& description,
                           const std::vector<ParamDoc>& rows);

// A loaded value for --resolved, typed and in the schema's key order (null: absent).
using ResolvedValue = nlohmann::ordered_json;
inline ResolvedValue point_value(const Vec2& p) { return ResolvedValue::array({p.x(), p.y()}); }

template <class T>
class Section {
 public:
  using Validator = std::function<void(const T&, const YAML::Node&, const LoadContext&,
                                       const std::string& path)>;

  Section(std::string title, std::string description)
      : title_(std::move(title)), description_(std::move(description)) {}

  // The key that chooses an option; `choices` are the registered names, `def` the default (empty:
  // the key is required).
  Section& selector(std::string key, std::string T::*field, std::vector<std::string> choices,
                    std::optional<std::string> def, std::string description) {
    if (def && std::find(choices.begin(), choices.end(), *def) == choices.end())
      throw std::logic_error("scene schema: default '" + *def + "' of '" + key + "' is not a choice");
    selector_key_ = key;
    selector_choices_ = choices;
    add({key, "name", "", def ? *def : "required", "one of: " + join_names(choices), "", description},
        {}, [=](const YAML::Node& n, T& t, const LoadContext& ctx, const std::string& path) {
          t.*field = read_text(n, ctx, path);  // membership checked by selected()
        },
        def ? std::function<void(T&)>([=](T& t) { t.*field = *def; }) : std::function<void(T&)>{},
        [=](const T& t) { return ResolvedValue(t.*field); });
    return *this;
  }

  // A list of numbers (e.g. polynomial coefficients); default empty.
  Section& reals(std::string key, std::vector<double> T::*field, std::string description,
                 std::vector<std::string> applies_to = {}) {
    add({key, "list of numbers", "", "[]", "", join_names(applies_to), description}, applies_to,
        [=](const YAML::Node& n, T& t, const LoadContext& ctx, const std::string& path) {
          if (!n.IsSequence()) ctx.fail(n, path, "expected a list of numbers [a, b, ...]");
          (t.*field).clear();
          for (std::size_t i = 0; i < n.size(); ++i)
            (t.*field).push_back(
                read_real(n[i], ctx, path + "[" + std::to_string(i) + "]", "", Bounds::none()));
        },
        [=](T& t) { (t.*field).clear(); }, [=](const T& t) { return ResolvedValue(t.*field); });
    return *this;
  }

  Section& real(std::string key, double T::*field, std::string unit, std::optional<double> def,
                Bounds bounds, std::string description, std::vector<std::string> applies_to = {}) {
    add({key, "number", unit, def ? format_number(*def) : "required", bounds.text(),
         join_names(applies_to), description},
        applies_to,
        [=](const YAML::Node& n, T& t, const LoadContext& ctx, const std::string& path) {
          t.*field = read_real(n, ctx, path, unit, bounds);
        },
        def ? std::function<void(T&)>([=](T& t) { t.*field = *def; }) : std::function<void(T&)>{},
        [=](const T& t) { return ResolvedValue(t.*field); });
    return *this;
  }

  template <class I>
  Section& integer(std::string key, I T::*field, std::type_identity_t<std::optional<I>> def, Bounds bounds,
                   std::string description, std::vector<std::string> applies_to = {}) {
    add({key, "integer", "", def ? std::to_string(*def) : "required", bounds.text(),
         join_names(applies_to), description},
        applies_to,
        [=](const YAML::Node& n, T& t, const LoadContext& ctx, const std::string& path) {
          t.*field = static_cast<I>(read_integer(n, ctx, path, bounds));
        },
        def ? std::function<void(T&)>([=](T& t) { t.*field = *def; }) : std::function<void(T&)>{},
        [=](const T& t) { return ResolvedValue(static_cast<long long>(t.*field)); });
    return *this;
  }

  Section& text(std::string key, std::string T::*field, std::optional<std::string> def,
                std::string description, std::vector<std::string> applies_to = {}) {
    add({key, "text", "", def ? (def->empty() ? "\"\"" : *def) : "required", "",
         join_names(applies_to), description},
        applies_to,
        [=](const YAML::Node& n, T& t, const LoadContext& ctx, const std::string& path) {
          t.*field = read_text(n, ctx, path);
        },
        def ? std::function<void(T&)>([=](T& t) { t.*field = *def; }) : std::function<void(T&)>{},
        [=](const T& t) { return ResolvedValue(t.*field); });
    return *this;
  }

  // Free text (a description): line breaks allowed.
  Section& prose(std::string key, std::string T::*field, std::string def, std::string description) {
    add({key, "text", "", def.empty() ? "\"\"" : def, "", "", description}, {},
        [=](const YAML::Node& n, T& t, const LoadContext& ctx, const std::string& path) {
          t.*field = read_prose(n, ctx, path);
        },
        [=](T& t) { t.*field = def; }, [=](const T& t) { return ResolvedValue(t.*field); });
    return *this;
  }

  Section& flag(std::string key, bool T::*field, bool def, std::string description,
                std::vector<std::string> applies_to = {}) {
    add({key, "true/false", "", def ? "true" : "false", "", join_names(applies_to), description},
        applies_to,
        [=](const YAML::Node& n, T& t, const LoadContext& ctx, const std::string& path) {
          t.*field = read_flag(n, ctx, path);
        },
        [=](T& t) { t.*field = def; }, [=](const T& t) { return ResolvedValue(t.*field); });
    return *this;
  }

  Section& names(std::string key, std::vector<std::string> T::*field, std::string description,
                 std::vector<std::string> applies_to = {}) {
    add({key, "list of names", "", "[]", "", join_names(applies_to), description}, applies_to,
        [=](const YAML::Node& n, T& t, const LoadContext& ctx, const std::string& path) {
          t.*field = read_names(n, ctx, path);
        },
        [=](T& t) { (t.*field).clear(); }, [=](const T& t) { return ResolvedValue(t.*field); });
    return *this;
  }

  // A required point [x, z] (required whenever it applies).
  Section& point(std::string key, Vec2 T::*field, std::string unit, std::string description,
                 std::vector<std::string> applies_to = {}) {
    add({key, "[x, z]", unit, "required", "", join_names(applies_to), description}, applies_to,
        [=](const YAML::Node& n, T& t, const LoadContext& ctx, const std::string& path) {
          t.*field = read_point(n, ctx, path, unit);
        },
        {}, [=](const T& t) { return point_value(t.*field); });
    return *this;
  }

  // An optional point [x, z] (absent: std::nullopt).
  Section& optional_point(std::string key, std::optional<Vec2> T::*field, std::string unit,
                          std::string description, std::vector<std::string> applies_to = {}) {
    add({key, "[x, z]", unit, "absent", "", join_names(applies_to), description}, applies_to,
        [=](const YAML::Node& n, T& t, const LoadContext& ctx, const std::string& path) {
          t.*field = read_point(n, ctx, path, unit);
        },
        [=](T& t) { t.*field = std::nullopt; },
        [=](const T& t) { return t.*field ? point_value(*(t.*field)) : ResolvedValue(); });
    return *this;
  }

  Section& points(std::string key, std::vector<Vec2> T::*field, std::string unit,
                  std::size_t min_count, std::string description,
                  std::vector<std::string> applies_to = {}) {
    add({key, "list of [x, z]", unit, "required", "at least " + std::to_string(min_count) + " points",
         join_names(applies_to), description},
        applies_to,
        [=](const YAML::Node& n, T& t, const LoadContext& ctx, const std::string& path) {
          t.*field = read_points(n, ctx, path, unit, min_count);
        },
        {}, [=](const T& t) {
          ResolvedValue list = ResolvedValue::array();
          for (const Vec2& p : t.*field) list.push_back(point_value(p));
          return list;
        });
    return *this;
  }

  // A nested mapping; when absent its own defaults apply (or it is an error if `required`).
  template <class U>
  Section& section(std::string key, U T::*field, const Section<U>& sub, bool required,
                   std::vector<std::string> applies_to = {}) {
    auto s = std::make_shared<Section<U>>(sub);
    add({key, "section", "", required ? "required" : "(defaults)", "", join_names(applies_to),
         "see " + sub.title()},
        applies_to,
        [=](const YAML::Node& n, T& t, const LoadContext& ctx, const std::string& path) {
          s->load(n, t.*field, ctx, path);
        },
        required ? std::function<void(T&)>{}
                 : std::function<void(T&)>([=](T& t) { s->load_defaults(t.*field); }),
        [=](const T& t) { return s->resolve(t.*field); });
    children_.push_back([s](std::string& out, const std::string& path) { s->document(out, path); });
    child_keys_.push_back(key);
    return *this;
  }

  // A nested mapping whose presence switches something on (absent: std::nullopt).
  template <class U>
  Section& optional_section(std::string key, std::optional<U> T::*field, const Section<U>& sub,
                            std::string description) {
    auto s = std::make_shared<Section<U>>(sub);
    add({key, "section", "", "absent (off)", "", "", description + "; see " + sub.title()}, {},
        [=](const YAML::Node& n, T& t, const LoadContext& ctx, const std::string& path) {
          U value{};
          s->load(n, value, ctx, path);
          t.*field = std::move(value);
        },
        [=](T& t) { t.*field = std::nullopt; },
        [=](const T& t) { return t.*field ? s->resolve(*(t.*field)) : ResolvedValue(); });
    children_.push_back([s](std::string& out, const std::string& path) { s->document(out, path); });
    child_keys_.push_back(key);
    return *this;
  }

  // A list of mappings, each loaded by `item`.
  template <class U>
  Section& list(std::string key, std::vector<U> T::*field, const Section<U>& item,
                std::size_t min_items, std::string description) {
    auto s = std::make_shared<Section<U>>(item);
    add({key, "list", "", min_items ? "required" : "[]", "at least " + std::to_string(min_items),
         "", description + "; each item: see " + item.title()},
        {},
        [=](const YAML::Node& n, T& t, const LoadContext& ctx, const std::string& path) {
          if (!n.IsSequence()) ctx.fail(n, path, "expected a list (lines starting with '- ')");
          if (n.size() < min_items)
            ctx.fail(n, path, "expected at least " + std::to_string(min_items) + " items");
          (t.*field).clear();
          for (std::size_t i = 0; i < n.size(); ++i) {
            U value{};
            s->load(n[i], value, ctx, path + "[" + std::to_string(i) + "]");
            (t.*field).push_back(std::move(value));
          }
        },
        min_items ? std::function<void(T&)>{}
                  : std::function<void(T&)>([=](T& t) { (t.*field).clear(); }),
        [=](const T& t) {
          ResolvedValue items = ResolvedValue::array();
          for (const U& v : t.*field) items.push_back(s->resolve(v));
          return items;
        });
    children_.push_back(
        [s](std::string& out, const std::string& path) { s->document(out, path + "[]"); });
    child_keys_.push_back(key);
    return *this;
  }

  // A check over the whole loaded section (cross-key consistency), run after all keys are loaded.
  Section& check(Validator v) {
    validators_.push_back(std::move(v));
    return *this;
  }

  const std::string& title() const { return title_; }

  void load(const YAML::Node& node, T& target, const LoadContext& ctx,
            const std::string& path) const {
    if (!node.IsMap()) ctx.fail(node, path, "expected a mapping of keys (" + title_ + ")");
    const std::string choice = selected(node, ctx, path);
    std::vector<std::string> seen;  // yaml-cpp keeps duplicate keys and node[key] reads the first
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string key = it->first.Scalar();
      const Entry* e = find(key);
      if (!e) ctx.fail(it->first, join_path(path, key), unknown_key_message(key));
      if (std::find(seen.begin(), seen.end(), key) != seen.end())
        ctx.fail(it->first, join_path(path, key),
                 "a key may appear only once in a mapping; remove the repeated '" + key + "'");
      seen.push_back(key);
      if (!applies(*e, choice))
        ctx.fail(it->first, join_path(path, key),
                 "applies only when " + selector_key_ + " is " + e->doc.applies_to + " (here " +
                     selector_key_ + " is '" + choice + "')");
    }
    for (const Entry& e : entries_) {
      if (!applies(e, choice)) continue;
      const YAML::Node value = node[e.doc.key];
      if (value.IsDefined() && !value.IsNull()) {
        e.load(value, target, ctx, join_path(path, e.doc.key));
      } else if (e.set_default) {
        e.set_default(target);
      } else {
        ctx.fail(node, join_path(path, e.doc.key),
                 "missing; expected " + describe(e.doc) + " (" + e.doc.description + ")");
      }
    }
    for (const auto& v : validators_) v(target, node, ctx, path);
  }

  // Applies every default (used when an optional section is absent). Sections with required keys
  // must not be optional; that is a schema bug and it throws.
  void load_defaults(T& target) const {
    for (const Entry& e : entries_) {
      if (!e.doc.applies_to.empty()) continue;
      if (!e.set_default)
        throw std::logic_error("scene schema: section '" + title_ + "' has required key '" +
                               e.doc.key + "' but was declared optional");
      e.set_default(target);
    }
  }

  // The section as loaded: every key that applies to its chosen option with its value, defaults
  // included, absent optional values left out (what `flume check --resolved` prints).
  ResolvedValue resolve(const T& t) const {
    ResolvedValue out = ResolvedValue::object();
    const std::string choice =
        selector_key_.empty() ? std::string() : find(selector_key_)->emit(t).template get<std::string>();
    for (const Entry& e : entries_) {
      if (!applies(e, choice)) continue;
      ResolvedValue v = e.emit(t);
      if (!v.is_null()) out[e.doc.key] = std::move(v);
    }
    return out;
  }

  void document(std::string& out, const std::string& path) const {
    std::vector<ParamDoc> rows;
    for (const Entry& e : entries_) rows.push_back(e.doc);
    out += markdown_table(path.empty() ? title_ : "`" + path + "` (" + title_ + ")", description_,
                          rows);
    for (std::size_t i = 0; i < children_.size(); ++i)
      children_[i](out, join_path(path, child_keys_[i]));
  }

 private:
  struct Entry {
    ParamDoc doc;
    std::vector<std::string> applies_to;
    std::function<void(const YAML::Node&, T&, const LoadContext&, const std::string&)> load;
    std::function<void(T&)> set_default;  // empty: required
    std::function<ResolvedValue(const T&)> emit;   // the loaded value (null: absent)
  };

  void add(ParamDoc doc, std::vector<std::string> applies_to,
           std::function<void(const YAML::Node&, T&, const LoadContext&, const std::string&)> load,
           std::function<void(T&)> set_default, std::function<ResolvedValue(const T&)> emit) {
    if (find(doc.key)) throw std::logic_error("scene schema: key '" + doc.key + "' declared twice");
    entries_.push_back({std::move(doc), std::move(applies_to), std::move(load),
                        std::move(set_default), std::move(emit)});
  }

  const Entry* find(const std::string& key) const {
    for (const Entry& e : entries_)
      if (e.doc.key == key) return &e;
    return nullptr;
  }

  bool applies(const Entry& e, const std::string& choice) const {
    return e.applies_to.empty() ||
           std::find(e.applies_to.begin(), e.applies_to.end(), choice) != e.applies_to.end();
  }

  std::string selected(const YAML::Node& node, const LoadContext& ctx,
                       const std::string& path) const {
    if (selector_key_.empty()) return {};
    const Entry* e = find(selector_key_);
    const YAML::Node v = node[selector_key_];
    if (v.IsDefined() && !v.IsNull()) {
      const std::string c = read_text(v, ctx, join_path(path, selector_key_));
      if (std::find(selector_choices_.begin(), selector_choices_.end(), c) ==
          selector_choices_.end())
        ctx.fail(v, join_path(path, selector_key_),
                 "expected one of " + join_names(selector_choices_) + "; got '" + c + "'");
      return c;
    }
    if (!e->set_default)
      ctx.fail(node, join_path(path, selector_key_), "missing; expected " + describe(e->doc));
    return e->doc.default_text;  // the selector's default is its first choice
  }

  std::string unknown_key_message(const std::string& key) const;
  static std::string describe(const ParamDoc& d) {
    std::string s = d.type;
    if (!d.unit.empty()) s += " in " + d.unit;
    if (!d.bounds_text.empty() && d.bounds_text != "any") s += ", " + d.bounds_text;
    return s;
  }
  static std::string format_number(double v);

  std::string title_, description_;
  std::string selector_key_;
  std::vector<std::string> selector_choices_;
  std::vector<Entry> entries_;
  std::vector<std::function<void(std::string&, const std::string&)>> children_;
  std::vector<std::string> child_keys_;
  std::vector<Validator> validators_;
};

std::string unknown_key_text(const std::string& key, const std::vector<std::string>& known);
std::string format_scene_number(double v);

template <class T>
std::string Section<T>::unknown_key_message(const std::string& key) const {
  std::vector<std::string> known;
  for (const Entry& e : entries_) known.push_back(e.doc.key);
  return unknown_key_text(key, known);
}

template <class T>
std::string Section<T>::format_number(double v) {
  return format_scene_number(v);
}

}  // namespace coflume::scene
