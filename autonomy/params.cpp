#include "autonomy/params.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>

#include <yaml-cpp/yaml.h>

namespace msh::autonomy {

namespace {

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) {
    if (!out.empty()) out += '\n';
    out += l;
  }
  return out;
}

bool valid_name(std::string_view name) {
  if (name.empty() || name.front() == '.' || name.back() == '.') return false;
  char prev = '.';
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.';
    if (!ok || (c == '.' && prev == '.')) return false;
    prev = c;
  }
  return true;
}

/// `file:line:col` of a node (yaml-cpp marks are 0-based; we print 1-based).
std::string where(std::string_view source, const YAML::Mark& mark) {
  std::string s(source);
  if (mark.line >= 0) {
    s += ':' + std::to_string(mark.line + 1) + ':' + std::to_string(mark.column + 1);
  }
  return s;
}

const char* node_kind(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Scalar:
      return node.Tag() == "!" ? "a quoted string" : "a scalar";
    default:
      return "an undefined node";
  }
}

bool parse_bool(const std::string& s, bool* out) {
  if (s == "true" || s == "True" || s == "TRUE") {
    *out = true;
    return true;
  }
  if (s == "false" || s == "False" || s == "FALSE") {
    *out = false;
    return true;
  }
  return false;
}

bool parse_int(const std::string& s, std::int64_t* out) {
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b != e && *b == '+') ++b;
  auto [ptr, ec] = std::from_chars(b, e, *out);
  return ec == std::errc() && ptr == e && b != e;
}

bool parse_double(const std::string& s, double* out) {
  const char* b = s.data();
  const char* e = s.data() + s.size();
  if (b != e && *b == '+') ++b;
  auto [ptr, ec] = std::from_chars(b, e, *out, std::chars_format::general);
  return ec == std::errc() && ptr == e && b != e && std::isfinite(*out);
}

std::string format_double(double v) {
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  std::string s(buf, ec == std::errc() ? ptr : buf);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        out += c;
    }
  }
  return out + '"';
}

std::string format_value(const ParamValue& v) {
  switch (v.index()) {
    case 0:
      return std::get<bool>(v) ? "true" : "false";
    case 1:
      return std::to_string(std::get<std::int64_t>(v));
    case 2:
      return format_double(std::get<double>(v));
    case 3:
      return quote(std::get<std::string>(v));
    default: {
      std::string s = "[";
      const auto& vec = std::get<std::vector<double>>(v);
      for (std::size_t i = 0; i < vec.size(); ++i) {
        if (i > 0) s += ", ";
        s += format_double(vec[i]);
      }
      return s + "]";
    }
  }
}

std::string range_text(const ParameterServer::Entry& e) {
  if (e.type == ParamType::kInt) {
    return "[" + std::to_string(static_cast<std::int64_t>(e.min)) + ", " +
           std::to_string(static_cast<std::int64_t>(e.max)) + "]";
  }
  return "[" + format_double(e.min) + ", " + format_double(e.max) + "]";
}

/// Converts one YAML node to the entry's type. Returns false and sets *why on failure.
bool convert(const ParameterServer::Entry& e, const YAML::Node& node, ParamValue* out,
             std::string* why, YAML::Mark* bad_mark) {
  const auto expected = [&](const YAML::Node& n) {
    std::string got = node_kind(n);
    if (n.IsScalar()) got += " '" + n.Scalar() + "'";
    *why = std::string("expected ") + (e.type == ParamType::kInt ? "an " : "a ") +
           param_type_name(e.type) + ", got " + got;
    *bad_mark = n.Mark();
    return false;
  };
  const bool plain = node.IsScalar() && node.Tag() != "!";
  switch (e.type) {
    case ParamType::kBool: {
      bool b = false;
      if (!plain || !parse_bool(node.Scalar(), &b)) return expected(node);
      *out = b;
      return true;
    }
    case ParamType::kInt: {
      std::int64_t i = 0;
      if (!plain || !parse_int(node.Scalar(), &i)) return expected(node);
      *out = i;
      return true;
    }
    case ParamType::kDouble: {
      double d = 0.0;
      if (!plain || !parse_double(node.Scalar(), &d)) return expected(node);
      *out = d;
      return true;
    }
    case ParamType::kString:
      if (!node.IsScalar()) return expected(node);
      *out = node.Scalar();
      return true;
    case ParamType::kDoubleVector: {
      if (!node.IsSequence()) return expected(node);
      std::vector<double> vec;
      for (const auto& item : node) {
        double d = 0.0;
        if (!item.IsScalar() || item.Tag() == "!" || !parse_double(item.Scalar(), &d)) {
          std::string got = node_kind(item);
          if (item.IsScalar()) got += " '" + item.Scalar() + "'";
          *why = "list element " + std::to_string(vec.size()) + ": expected a number, got " + got;
          *bad_mark = item.Mark();
          return false;
        }
        vec.push_back(d);
      }
      *out = std::move(vec);
      return true;
    }
  }
  return false;
}

/// One pending assignment of a load (applied only if the whole file is clean).
struct Pending {
  std::size_t index = 0;
  ParamValue value;
  std::string origin;
};

}  // namespace

const char* param_type_name(ParamType type) {
  switch (type) {
    case ParamType::kBool:
      return "bool";
    case ParamType::kInt:
      return "int";
    case ParamType::kDouble:
      return "double";
    case ParamType::kString:
      return "string";
    case ParamType::kDoubleVector:
      return "double list";
  }
  return "?";
}

ParamError::ParamError(std::vector<std::string> errors)
    : msh::config::InputError(join_lines(errors)), errors_(std::move(errors)) {}

std::size_t ParameterServer::add(std::string_view name, ParamType type, ParamValue value,
                                 bool has_range, double min, double max, std::string_view doc) {
  const std::string n(name);
  if (!valid_name(name)) {
    throw std::logic_error("parameter '" + n +
                           "': invalid name (use [a-z0-9_] segments joined by '.')");
  }
  if (by_name_.count(name) != 0) throw std::logic_error("parameter '" + n + "' declared twice");
  // A name may not be a group prefix of another one ("a.b" and "a.b.c").
  const std::string group = n + ".";
  auto it = by_name_.lower_bound(group);
  if (it != by_name_.end() && it->first.compare(0, group.size(), group) == 0) {
    throw std::logic_error("parameter '" + n + "' is also a group ('" + it->first + "')");
  }
  for (std::size_t dot = n.find('.'); dot != std::string::npos; dot = n.find('.', dot + 1)) {
    if (by_name_.count(std::string_view(n).substr(0, dot)) != 0) {
      throw std::logic_error("parameter '" + n + "' is inside parameter '" + n.substr(0, dot) +
                             "'");
    }
  }
  if (has_range && !(min <= max)) {
    throw std::logic_error("parameter '" + n + "': min > max");
  }
  Entry e;
  e.name = n;
  e.type = type;
  e.value = value;
  e.default_value = std::move(value);
  e.has_range = has_range;
  e.min = min;
  e.max = max;
  e.doc = std::string(doc);
  if (!in_range(e, e.value)) {
    throw std::logic_error("parameter '" + n + "': default out of range " + range_text(e));
  }
  entries_.push_back(std::move(e));
  by_name_.emplace(n, entries_.size() - 1);
  return entries_.size() - 1;
}

bool ParameterServer::has(std::string_view name) const {
  return by_name_.count(name) != 0;
}

const ParameterServer::Entry* ParameterServer::find(std::string_view name) const {
  auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : &entries_[it->second];
}

std::size_t ParameterServer::index_of(std::string_view name, ParamType type) const {
  auto it = by_name_.find(name);
  if (it == by_name_.end()) {
    throw std::logic_error("parameter '" + std::string(name) + "' is not declared");
  }
  if (entries_[it->second].type != type) {
    throw std::logic_error("parameter '" + std::string(name) + "' is a " +
                           param_type_name(entries_[it->second].type) + ", not a " +
                           param_type_name(type));
  }
  return it->second;
}

bool ParameterServer::in_range(const Entry& e, const ParamValue& v) const {
  if (!e.has_range) return true;
  switch (e.type) {
    case ParamType::kInt: {
      const auto i = static_cast<double>(std::get<std::int64_t>(v));
      return i >= e.min && i <= e.max;
    }
    case ParamType::kDouble: {
      const double d = std::get<double>(v);
      return d >= e.min && d <= e.max;
    }
    case ParamType::kDoubleVector:
      for (double d : std::get<std::vector<double>>(v)) {
        if (!(d >= e.min && d <= e.max)) return false;
      }
      return true;
    default:
      return true;
  }
}

void ParameterServer::assign(std::size_t index, ParamValue value, std::string origin) {
  entries_[index].value = std::move(value);
  entries_[index].origin = std::move(origin);
}

const std::string& ParameterServer::origin(std::string_view name) const {
  const Entry* e = find(name);
  if (e == nullptr) throw std::logic_error("parameter '" + std::string(name) + "' is not declared");
  return e->origin;
}

std::vector<const ParameterServer::Entry*> ParameterServer::entries() const {
  std::vector<const Entry*> out;
  out.reserve(by_name_.size());
  for (const auto& [name, index] : by_name_)
    out.push_back(&entries_[index]);
  return out;
}

void ParameterServer::load_yaml_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParamError({path + ": cannot open parameter file"});
  std::ostringstream ss;
  ss << in.rdbuf();
  load_yaml_string(ss.str(), path);
}

void ParameterServer::load_yaml_string(std::string_view yaml, std::string_view source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::ParserException& ex) {
    throw ParamError({where(source_name, ex.mark) + ": YAML syntax error: " + ex.msg});
  }
  if (root.IsNull()) return;  // an empty file overrides nothing
  if (!root.IsMap()) {
    throw ParamError({where(source_name, root.Mark()) +
                      ": a parameter file must be a map of names to values, got " +
                      node_kind(root)});
  }

  std::vector<std::string> errors;
  std::vector<Pending> pending;
  std::map<std::string, std::string> seen;  // name -> where it was set in this file

  // Depth-first walk of nested maps in document order; each key is joined to its parent's
  // name with '.'.
  const auto walk = [&](auto&& self, const YAML::Node& map, const std::string& prefix) -> void {
    for (const auto& kv : map) {
      const YAML::Node& key = kv.first;
      const YAML::Node& val = kv.second;
      if (!key.IsScalar()) {
        errors.push_back(where(source_name, key.Mark()) + ": parameter keys must be plain names");
        continue;
      }
      const std::string name = prefix.empty() ? key.Scalar() : prefix + "." + key.Scalar();
      const std::string at = where(source_name, key.Mark());
      auto it = by_name_.find(name);
      if (it != by_name_.end()) {
        auto [s, inserted] = seen.emplace(name, at);
        if (!inserted) {
          errors.push_back(at + ": parameter '" + name + "': set twice (first at " + s->second +
                           ")");
          continue;
        }
        const Entry& e = entries_[it->second];
        ParamValue v;
        std::string why;
        YAML::Mark bad = val.Mark();
        if (val.IsNull() && e.type != ParamType::kString) {
          errors.push_back(at + ": parameter '" + name + "': missing value (expected a " +
                           param_type_name(e.type) + ")");
        } else if (!convert(e, val, &v, &why, &bad)) {
          errors.push_back(where(source_name, bad) + ": parameter '" + name + "': " + why);
        } else if (!in_range(e, v)) {
          errors.push_back(where(source_name, val.Mark()) + ": parameter '" + name +
                           "': " + format_value(v) + " out of range " + range_text(e));
        } else {
          pending.push_back({it->second, std::move(v), where(source_name, val.Mark())});
        }
        continue;
      }
      const std::string group = name + ".";
      auto g = by_name_.lower_bound(group);
      const bool is_group = g != by_name_.end() && g->first.compare(0, group.size(), group) == 0;
      if (!is_group) {
        errors.push_back(at + ": parameter '" + name + "': unknown parameter");
        continue;
      }
      if (!val.IsMap()) {
        errors.push_back(where(source_name, val.Mark()) + ": parameter '" + name +
                         "': is a group of parameters, expected a map, got " + node_kind(val));
        continue;
      }
      self(self, val, name);
    }
  };
  walk(walk, root, "");
  if (!errors.empty()) throw ParamError(std::move(errors));
  for (auto& p : pending)
    assign(p.index, std::move(p.value), std::move(p.origin));
}

void ParameterServer::apply_override(std::string_view assignment) {
  const auto eq = assignment.find('=');
  const std::string src = "override '" + std::string(assignment) + "'";
  if (eq == std::string_view::npos || eq == 0) {
    throw ParamError({src + ": expected name=value"});
  }
  const std::string name(assignment.substr(0, eq));
  const Entry* e = find(name);
  if (e == nullptr) throw ParamError({src + ": parameter '" + name + "': unknown parameter"});
  YAML::Node node;
  try {
    node = YAML::Load(std::string(assignment.substr(eq + 1)));
  } catch (const YAML::ParserException& ex) {
    throw ParamError({src + ": parameter '" + name + "': YAML syntax error: " + ex.msg});
  }
  ParamValue v;
  std::string why;
  YAML::Mark bad;
  if (e->type == ParamType::kString && node.IsNull()) {
    v = std::string();
  } else if (!convert(*e, node, &v, &why, &bad)) {
    throw ParamError({src + ": parameter '" + name + "': " + why});
  }
  if (!in_range(*e, v)) {
    throw ParamError({src + ": parameter '" + name + "': " + format_value(v) + " out of range " +
                      range_text(*e)});
  }
  assign(by_name_.find(name)->second, std::move(v), src);
}

std::string ParameterServer::dump_yaml() const {
  // Names are sorted, so every group's members are contiguous: emit a group header whenever
  // the path differs from the previous name's.
  std::string out = "# msh autonomy parameters: effective values\n";
  std::vector<std::string> prev;
  for (const auto& [name, index] : by_name_) {
    std::vector<std::string> segs;
    std::size_t start = 0;
    for (std::size_t dot = name.find('.');; dot = name.find('.', start)) {
      segs.push_back(name.substr(start, dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    std::size_t common = 0;
    while (common < prev.size() && common + 1 < segs.size() && prev[common] == segs[common]) {
      ++common;
    }
    for (std::size_t d = common; d + 1 < segs.size(); ++d) {
      out += std::string(2 * d, ' ') + segs[d] + ":\n";
    }
    const Entry& e = entries_[index];
    const std::string indent(2 * (segs.size() - 1), ' ');
    std::string doc = e.doc;
    std::replace(doc.begin(), doc.end(), '\n', ' ');
    out += indent + "# " + doc + " (" + param_type_name(e.type);
    if (e.has_range) out += ", range " + range_text(e);
    out += ")\n";
    out += indent + segs.back() + ": " + format_value(e.value) + "\n";
    segs.pop_back();
    prev = std::move(segs);
  }
  return out;
}

}  // namespace msh::autonomy
