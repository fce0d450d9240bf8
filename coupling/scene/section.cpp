#include "coupling/scene/section.hpp"

#include "coupling/scene/scene_composition.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

namespace coflume::scene {

bool Bounds::contains(double v) const {
  if (min && (min_open ? !(v > *min) : !(v >= *min))) return false;
  if (max && (max_open ? !(v < *max) : !(v <= *max))) return false;
  return true;
}

std::string Bounds::text() const {
  if (min && max)
    return fmt::format("{}{}, {}{}", min_open ? "(" : "[", format_scene_number(*min),
                       format_scene_number(*max), max_open ? ")" : "]");
  if (min) return fmt::format("{} {}", min_open ? ">" : ">=", format_scene_number(*min));
  if (max) return fmt::format("{} {}", max_open ? "<" : "<=", format_scene_number(*max));
  return "any";
}

void LoadContext::fail(const YAML::Node& at, const std::string& key_path,
                       const std::string& expected) const {
  throw SceneError(file_of(key_path), line_in_source(at, key_path), key_path, expected);
}

const std::string& LoadContext::file_of(const std::string& key_path) const {
  return sources ? sources->file_of(key_path) : file;
}

int LoadContext::line_in_source(const YAML::Node& at, const std::string& key_path) const {
  return SceneSources::is_setting(file_of(key_path)) ? 0 : line_of(at);
}

void LoadContext::count_value(const YAML::Node& at, const std::string& key_path) const {
  if (++values_read > kMaxSceneValues)
    fail(at, key_path,
         fmt::format("expected a scene of at most {} values once YAML aliases are expanded", kMaxSceneValues));
}

int line_of(const YAML::Node& node) {
  if (!node.IsDefined()) return 0;  // a key the file does not have
  const YAML::Mark m = node.Mark();
  return m.line < 0 ? 0 : m.line + 1;
}

std::string join_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string format_scene_number(double v) { return fmt::format("{:g}", v); }

namespace {
const char* kind_of(const YAML::Node& n) {
  if (n.IsMap()) return "a mapping";
  if (n.IsSequence()) return "a list";
  if (n.IsNull()) return "nothing";
  return "a value";
}

std::string unit_text(const std::string& unit) { return unit.empty() ? "" : " in " + unit; }
}  // namespace

double read_real(const YAML::Node& n, const LoadContext& ctx, const std::string& path,
                 const std::string& unit, const Bounds& bounds) {
  if (!n.IsScalar())
    ctx.fail(n, path, fmt::format("expected a number{}, got {}", unit_text(unit), kind_of(n)));
  ctx.count_value(n, path);
  double v = 0.0;
  if (!YAML::convert<double>::decode(n, v) || !std::isfinite(v))
    ctx.fail(n, path,
             fmt::format("expected a finite number{}, got '{}'", unit_text(unit), n.Scalar()));
  if (!bounds.contains(v))
    ctx.fail(n, path,
             fmt::format("expected a number{}, {}, got {}", unit_text(unit), bounds.text(),
                         n.Scalar()));
  return v;
}

int read_integer(const YAML::Node& n, const LoadContext& ctx, const std::string& path,
                 const Bounds& bounds) {
  const double v = read_real(n, ctx, path, "", bounds);
  if (v != std::floor(v) || std::abs(v) > 2.0e9)
    ctx.fail(n, path, fmt::format("expected a whole number, got '{}'", n.Scalar()));
  return static_cast<int>(v);
}

std::size_t utf8_error_at(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
    const unsigned char c = byte(i);
    if (c < 0x80) {
      ++i;
      continue;
    }
    // Lead byte: the sequence length and the smallest code point it may encode (no overlong forms).
    std::size_t n = 0;
    char32_t cp = 0, min = 0;
    if ((c & 0xE0) == 0xC0) n = 2, cp = c & 0x1F, min = 0x80;
    else if ((c & 0xF0) == 0xE0) n = 3, cp = c & 0x0F, min = 0x800;
    else if ((c & 0xF8) == 0xF0) n = 4, cp = c & 0x07, min = 0x10000;
    else return i;
    if (i + n > s.size()) return i;
    for (std::size_t k = 1; k < n; ++k) {
      if ((byte(i + k) & 0xC0) != 0x80) return i;
      cp = (cp << 6) | (byte(i + k) & 0x3F);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return i;
    i += n;
  }
  return std::string_view::npos;
}

namespace {
// Why a scene text cannot be used (empty: it can): it must be UTF-8 (it reaches the manifest's JSON
// and the HDF5 attributes) and free of control characters (a NUL would cut it where C strings take
// it: file paths, HDF5 names); prose may break lines.
std::string text_problem(std::string_view s, bool prose) {
  if (const std::size_t at = utf8_error_at(s); at != std::string_view::npos)
    return fmt::format("expected UTF-8 text; byte {} (0x{:02x}) starts no valid UTF-8 character", at,
                       static_cast<unsigned char>(s[at]));
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if ((c < 0x20 || c == 0x7f) && !(prose && (c == '\n' || c == '\t' || c == '\r')))
      return fmt::format("expected text without control characters; byte {} is 0x{:02x}{}", i, c,
                         prose ? "" : " (names are one line)");
  }
  return {};
}

std::string read_scalar_text(const YAML::Node& n, const LoadContext& ctx, const std::string& path, bool prose) {
  if (!n.IsScalar()) ctx.fail(n, path, fmt::format("expected {}, got {}", prose ? "text" : "a name", kind_of(n)));
  ctx.count_value(n, path);
  if (const std::string why = text_problem(n.Scalar(), prose); !why.empty()) ctx.fail(n, path, why);
  return n.Scalar();
}
}  // namespace

std::string read_text(const YAML::Node& n, const LoadContext& ctx, const std::string& path) {
  return read_scalar_text(n, ctx, path, false);
}

std::string read_prose(const YAML::Node& n, const LoadContext& ctx, const std::string& path) {
  return read_scalar_text(n, ctx, path, true);
}

bool read_flag(const YAML::Node& n, const LoadContext& ctx, const std::string& path) {
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
    ctx.fail(n, path, "expected true or false");
  ctx.count_value(n, path);
  return v;
}

Vec2 read_point(const YAML::Node& n, const LoadContext& ctx, const std::string& path,
                const std::string& unit) {
  if (!n.IsSequence() || n.size() != 2)
    ctx.fail(n, path, fmt::format("expected a point [x, z]{}", unit_text(unit)));
  return {read_real(n[0], ctx, path, unit, Bounds::none()),
          read_real(n[1], ctx, path, unit, Bounds::none())};
}

std::vector<Vec2> read_points(const YAML::Node& n, const LoadContext& ctx, const std::string& path,
                              const std::string& unit, std::size_t min_count) {
  if (!n.IsSequence())
    ctx.fail(n, path, fmt::format("expected a list of points [[x, z], ...]{}", unit_text(unit)));
  if (n.size() < min_count)
    ctx.fail(n, path, fmt::format("expected at least {} points, got {}", min_count, n.size()));
  ctx.vertices_read += n.size();
  if (ctx.vertices_read > kMaxSceneVertices)
    ctx.fail(n, path,
             fmt::format("expected at most {} polygon and polyline vertices in the whole scene once YAML "
                         "aliases are expanded; this list brings them to {}",
                         kMaxSceneVertices, ctx.vertices_read));
  std::vector<Vec2> pts;
  for (std::size_t i = 0; i < n.size(); ++i)
    pts.push_back(read_point(n[i], ctx, fmt::format("{}[{}]", path, i), unit));
  return pts;
}

std::vector<std::string> read_names(const YAML::Node& n, const LoadContext& ctx,
                                    const std::string& path) {
  if (!n.IsSequence()) ctx.fail(n, path, "expected a list of names [a, b]");
  std::vector<std::string> names;
  for (std::size_t i = 0; i < n.size(); ++i)
    names.push_back(read_text(n[i], ctx, fmt::format("{}[{}]", path, i)));
  return names;
}

std::string unknown_key_text(const std::string& key, const std::vector<std::string>& known) {
  // A key with the right stem but another unit suffix (d0_mm for d0_m) is the commonest slip.
  const auto stem = [](const std::string& k) { return k.substr(0, k.rfind('_')); };
  for (const auto& k : known)
    if (k != key && k.find('_') != std::string::npos && key.find('_') != std::string::npos &&
        stem(k) == stem(key))
      return fmt::format("unknown key (wrong unit?): did you mean '{}'? Keys here: {}", k,
                         join_names(known));
  return fmt::format("unknown key; expected one of: {}", join_names(known));
}

std::string markdown_table(const std::string& heading, const std::string& description,
                           const std::vector<ParamDoc>& rows) {
  std::ostringstream out;
  out << "\n### " << heading << "\n\n" << description << "\n\n";
  out << "| key | type | unit | default | bounds | applies to | description |\n";
  out << "|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows)
    out << "| `" << r.key << "` | " << r.type << " | " << (r.unit.empty() ? "-" : r.unit) << " | "
        << r.default_text << " | " << (r.bounds_text.empty() ? "-" : r.bounds_text) << " | "
        << (r.applies_to.empty() ? "all" : r.applies_to) << " | " << r.description << " |\n";
  return out.str();
}

}  // namespace coflume::scene
