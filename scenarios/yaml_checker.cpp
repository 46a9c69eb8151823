#include "scenarios/yaml_checker.hpp"

#include <cmath>
#include <filesystem>

namespace msh::scenarios {
namespace {
std::string where(const std::string& file, const YAML::Mark& mark) {
  if (mark.line < 0) return file;
  return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}
}  // namespace

YamlError::YamlError(const std::string& file, const YAML::Mark& mark, const std::string& message)
    : msh::config::InputError(where(file, mark) + ": " + message) {}

YAML::Node YamlChecker::load_file(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) {
    throw YamlError(path, YAML::Mark::null_mark(), "no such file");
  }
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw YamlError(path, e.mark, e.msg);
  }
}

void YamlChecker::fail(const YAML::Node& at, const std::string& message) const {
  throw YamlError(file_, at.Mark(), message);
}

void YamlChecker::require_map(const YAML::Node& node, std::string_view what,
                              std::initializer_list<std::string_view> allowed) const {
  if (!node.IsMap()) fail(node, std::string(what) + ": expected a map");
  for (const auto& kv : node) {
    const std::string key = kv.first.Scalar();
    bool known = false;
    for (std::string_view a : allowed)
      known = known || a == key;
    if (!known) {
      std::string list;
      for (std::string_view a : allowed)
        list += (list.empty() ? "" : ", ") + std::string(a);
      fail(kv.first, std::string(what) + ": unknown key '" + key + "' (allowed: " + list + ")");
    }
  }
}

double YamlChecker::number_in(const YAML::Node& map, const char* key, double fallback, double lo,
                              double hi) const {
  const YAML::Node n = map[key];
  if (!n) return fallback;
  const double v = as<double>(n, key);
  if (!std::isfinite(v) || v < lo || v > hi) {
    fail(n, std::string(key) + ": " + n.Scalar() + " is outside [" + std::to_string(lo) + ", " +
                std::to_string(hi) + "]");
  }
  return v;
}

std::string YamlChecker::existing_file(const YAML::Node& node, const char* what) const {
  namespace fs = std::filesystem;
  const std::string rel = as<std::string>(node, what);
  const fs::path p =
      fs::path(rel).is_absolute() ? fs::path(rel) : fs::path(file_).parent_path() / rel;
  std::error_code ec;
  if (!fs::exists(p, ec) || ec)
    fail(node, std::string(what) + ": file '" + p.string() + "' not found");
  const fs::path canonical = fs::weakly_canonical(p, ec);
  if (ec) fail(node, std::string(what) + ": cannot resolve '" + p.string() + "'");
  return canonical.string();
}

}  // namespace msh::scenarios
