#include "autonomy/params.hpp"

#include <algorithm>
#include <charconv>
#include <set>
#include <utility>

#include "config/join_lines.hpp"
#include "config/quote.hpp"
#include "config/reader.hpp"

namespace msh::autonomy {

namespace {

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

std::string format_double(double v) {
  char buf[64];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  std::string s(buf, ec == std::errc() ? ptr : buf);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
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
      return config::quoted(std::get<std::string>(v));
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

/// "expected a double, got a scalar 'x'" for a node that is not a `type`.
std::string expected_text(const char* article, const char* type, const config::Node& n) {
  std::string got = n.kind();
  if (n.is_scalar()) got += " '" + n.text() + "'";
  return std::string("expected ") + article + type + ", got " + got;
}

/// Converts one node to the entry's type (scalars by the config reader's policy). Returns
/// false, with *why and the offending node *bad, on failure.
bool convert(const ParameterServer::Entry& e, const config::Node& node, ParamValue* out,
             std::string* why, config::Node* bad) {
  const auto expected = [&](const config::Node& n) {
    *why = expected_text(e.type == ParamType::kInt ? "an " : "a ", param_type_name(e.type), n);
    *bad = n;
    return false;
  };
  const bool plain = node.is_scalar() && !node.is_quoted();
  switch (e.type) {
    case ParamType::kBool: {
      bool b = false;
      if (!plain || !config::parse_bool(node.text(), &b)) return expected(node);
      *out = b;
      return true;
    }
    case ParamType::kInt: {
      std::int64_t i = 0;
      if (!plain || !config::parse_int(node.text(), &i)) return expected(node);
      *out = i;
      return true;
    }
    case ParamType::kDouble: {
      double d = 0.0;
      if (!plain || !config::parse_double(node.text(), &d)) return expected(node);
      *out = d;
      return true;
    }
    case ParamType::kString:
      if (!node.is_scalar()) return expected(node);
      *out = node.text();
      return true;
    case ParamType::kDoubleVector: {
      if (!node.is_list()) return expected(node);
      std::vector<double> vec;
      for (const config::Node& item : node.items()) {
        double d = 0.0;
        if (!item.is_scalar() || item.is_quoted() || !config::parse_double(item.text(), &d)) {
          *why = "list element " + std::to_string(vec.size()) + ": " +
                 expected_text("a ", "number", item);
          *bad = item;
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
    : msh::config::InputError(config::join_lines(errors)), errors_(std::move(errors)) {}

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
  std::string text;
  try {
    text = config::read_text_file(path, "parameter file");
  } catch (const config::InputError& e) {
    throw ParamError({e.what()});
  }
  load_yaml_string(text, path);
}

/// The state of one load: errors, and the assignments to apply if there are none.
struct ParameterServer::Load {
  std::vector<std::string> errors;
  std::vector<Pending> pending;
  std::map<std::string, std::string> seen;  // name -> where it was set in this document
};

void ParameterServer::load_yaml_string(std::string_view yaml, std::string_view source_name) {
  config::Node root;
  try {
    root = config::Node::parse(yaml, std::string(source_name));
  } catch (const config::InputError& e) {
    throw ParamError({e.what()});
  }
  load_yaml(root);
}

void ParameterServer::load_yaml(const config::Node& root) {
  if (!root || root.is_null()) return;  // an empty document overrides nothing
  if (!root.is_map()) {
    throw ParamError(
        {root.where() + ": a parameter file must be a map of names to values, got " + root.kind()});
  }
  Load load;
  collect(root, "", &load);
  if (!load.errors.empty()) throw ParamError(std::move(load.errors));
  for (auto& p : load.pending)
    assign(p.index, std::move(p.value), std::move(p.origin));
}

// Depth-first walk of nested maps in document order; each key is joined to its parent's name
// with '.'.
void ParameterServer::collect(const config::Node& map, const std::string& prefix,
                              Load* load) const {
  for (const auto& [key, val] : map.entries()) {
    if (!key.is_scalar()) {
      load->errors.push_back(key.where() + ": parameter keys must be plain names");
      continue;
    }
    const std::string name = prefix.empty() ? key.text() : prefix + "." + key.text();
    const std::string at = key.where();
    auto it = by_name_.find(name);
    if (it != by_name_.end()) {
      auto [s, inserted] = load->seen.emplace(name, at);
      if (!inserted) {
        load->errors.push_back(at + ": parameter '" + name + "': set twice (first at " + s->second +
                               ")");
      } else {
        collect_value(it->second, key, val, load);
      }
      continue;
    }
    const std::string group = name + ".";
    auto g = by_name_.lower_bound(group);
    const bool is_group = g != by_name_.end() && g->first.compare(0, group.size(), group) == 0;
    if (!is_group) {
      load->errors.push_back(at + ": parameter '" + name + "': unknown parameter");
    } else if (!val.is_map()) {
      load->errors.push_back(val.where() + ": parameter '" + name +
                             "': is a group of parameters, expected a map, got " + val.kind());
    } else {
      collect(val, name, load);
    }
  }
}

void ParameterServer::collect_value(std::size_t index, const config::Node& key,
                                    const config::Node& val, Load* load) const {
  const Entry& e = entries_[index];
  ParamValue v;
  std::string why;
  config::Node bad = val;
  if (val.is_null() && e.type != ParamType::kString) {
    load->errors.push_back(key.where() + ": parameter '" + e.name +
                           "': missing value (expected a " + param_type_name(e.type) + ")");
  } else if (!convert(e, val, &v, &why, &bad)) {
    load->errors.push_back(bad.where() + ": parameter '" + e.name + "': " + why);
  } else if (!in_range(e, v)) {
    load->errors.push_back(val.where() + ": parameter '" + e.name + "': " + format_value(v) +
                           " out of range " + range_text(e));
  } else {
    load->pending.push_back({index, std::move(v), val.where()});
  }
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
  config::Node node;
  try {
    node = config::Node::parse(assignment.substr(eq + 1), src);
  } catch (const config::InputError& ex) {
    throw ParamError({src + ": parameter '" + name + "': " + ex.what()});
  }
  ParamValue v;
  std::string why;
  config::Node bad;
  if (e->type == ParamType::kString && node.is_null()) {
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
