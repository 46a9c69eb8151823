#include "config/reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace msh::config {

// ---- scalar policy ------------------------------------------------------------------------

bool parse_bool(std::string_view s, bool* out) {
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

namespace {
// The text without one leading '+' (a '+' before a '-' is no number).
bool unsigned_body(std::string_view s, const char** b, const char** e) {
  *b = s.data();
  *e = s.data() + s.size();
  if (*b != *e && **b == '+') {
    ++*b;
    if (*b != *e && **b == '-') return false;
  }
  return *b != *e;
}
}  // namespace

bool parse_int(std::string_view s, std::int64_t* out) {
  const char* b = nullptr;
  const char* e = nullptr;
  if (!unsigned_body(s, &b, &e)) return false;
  const auto [ptr, ec] = std::from_chars(b, e, *out);
  return ec == std::errc() && ptr == e;
}

bool parse_uint(std::string_view s, std::uint64_t* out) {
  const char* b = nullptr;
  const char* e = nullptr;
  if (!unsigned_body(s, &b, &e) || *b == '-') return false;
  const auto [ptr, ec] = std::from_chars(b, e, *out);
  return ec == std::errc() && ptr == e;
}

bool parse_double(std::string_view s, double* out) {
  const char* b = nullptr;
  const char* e = nullptr;
  if (!unsigned_body(s, &b, &e)) return false;
  const auto [ptr, ec] = std::from_chars(b, e, *out, std::chars_format::general);
  return ec == std::errc() && ptr == e && std::isfinite(*out);
}

bool is_null_text(std::string_view s) {
  return s.empty() || s == "~" || s == "null" || s == "Null" || s == "NULL";
}

std::string read_text_file(const std::string& path, std::string_view what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open " + std::string(what));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string place(const std::string& file, int line, int column) {
  if (line <= 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

// ---- Node ---------------------------------------------------------------------------------

struct Node::Data {
  YAML::Node node;
  std::shared_ptr<const std::string> file;
  bool present = true;  // false: an absent key (yaml-cpp's own Node() is a defined null)
};

namespace {
const std::string& empty_string() {
  static const std::string kEmpty;
  return kEmpty;
}
}  // namespace

Node::Node() = default;
Node::Node(std::shared_ptr<const Data> data) : d_(std::move(data)) {}

Node Node::parse(std::string_view text, const std::string& file) {
  auto data = std::make_shared<Data>();
  data->file = std::make_shared<const std::string>(file);
  try {
    data->node = YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    throw InputError(place(file, e.mark.line + 1, e.mark.column + 1) +
                     ": YAML syntax error: " + e.msg);
  }
  return Node(std::move(data));
}

Node Node::load_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": no such file");
  return parse(read_text_file(path, "the file"), path);
}

bool Node::defined() const {
  return d_ && d_->present && d_->node.IsDefined();
}
bool Node::is_null() const {
  return defined() && d_->node.IsNull();
}
bool Node::is_map() const {
  return defined() && d_->node.IsMap();
}
bool Node::is_list() const {
  return defined() && d_->node.IsSequence();
}
bool Node::is_scalar() const {
  return defined() && d_->node.IsScalar();
}
bool Node::is_quoted() const {
  return is_scalar() && d_->node.Tag() == "!";
}

const char* Node::kind() const {
  if (!defined()) return "an undefined node";
  if (is_map()) return "a map";
  if (is_list()) return "a list";
  if (is_null()) return "nothing (null)";
  return is_quoted() ? "a quoted string" : "a scalar";
}

const std::string& Node::text() const {
  return is_scalar() ? d_->node.Scalar() : empty_string();
}

std::size_t Node::size() const {
  return is_map() || is_list() ? d_->node.size() : 0;
}

const std::string& Node::file() const {
  return d_ && d_->file ? *d_->file : empty_string();
}

int Node::line() const {
  if (!defined()) return 0;
  const YAML::Mark m = d_->node.Mark();
  return m.line < 0 ? 0 : m.line + 1;
}

int Node::column() const {
  if (!defined()) return 0;
  const YAML::Mark m = d_->node.Mark();
  return m.line < 0 ? 0 : m.column + 1;
}

std::string Node::where() const {
  return place(file(), line(), column());
}

void Node::fail(const std::string& message) const {
  throw InputError(where() + ": " + message);
}

Node Node::operator[](std::string_view key) const {
  auto data = std::make_shared<Data>();
  data->file = d_ ? d_->file : nullptr;
  data->present = false;
  if (is_map()) {
    const YAML::Node& map = d_->node;
    for (const auto& kv : map) {
      if (kv.first.IsScalar() && kv.first.Scalar() == key) {
        data->node = kv.second;
        data->present = true;
        break;
      }
    }
  }
  return Node(std::move(data));
}

Node Node::operator[](std::size_t i) const {
  auto data = std::make_shared<Data>();
  data->file = d_ ? d_->file : nullptr;
  data->present = is_list() && i < d_->node.size();
  if (data->present) {
    const YAML::Node& list = d_->node;
    data->node = list[i];
  }
  return Node(std::move(data));
}

std::vector<Node> Node::items() const {
  std::vector<Node> out;
  if (!is_list()) return out;
  for (const auto& item : d_->node)
    out.push_back(Node(std::make_shared<Data>(Data{item, d_->file, true})));
  return out;
}

std::vector<std::pair<Node, Node>> Node::entries() const {
  std::vector<std::pair<Node, Node>> out;
  if (!is_map()) return out;
  for (const auto& kv : d_->node) {
    out.emplace_back(Node(std::make_shared<Data>(Data{kv.first, d_->file, true})),
                     Node(std::make_shared<Data>(Data{kv.second, d_->file, true})));
  }
  return out;
}

namespace {
// Fails at the first key of `map` given twice, or not in `allowed` (when given):
// "what: unknown key 'k' (allowed: ...)", "what: duplicate key 'k'".
template <typename List>
void check_keys(const Node& map, std::string_view what, const List* allowed) {
  const std::string prefix = what.empty() ? std::string() : std::string(what) + ": ";
  std::vector<std::string> seen;
  for (const auto& [key, value] : map.entries()) {
    (void)value;
    if (std::find(seen.begin(), seen.end(), key.text()) != seen.end()) {
      key.fail(prefix + "duplicate key '" + key.text() + "'");
    }
    seen.push_back(key.text());
    if (allowed == nullptr ||
        std::find(allowed->begin(), allowed->end(), key.text()) != allowed->end()) {
      continue;
    }
    std::string list;
    for (std::string_view a : *allowed)
      list += (list.empty() ? "" : ", ") + std::string(a);
    key.fail(prefix + "unknown key '" + key.text() + "' (allowed: " + list + ")");
  }
}
}  // namespace

void Node::require_map(std::string_view what,
                       std::initializer_list<std::string_view> allowed) const {
  if (!is_map()) fail(std::string(what) + ": expected a map");
  check_keys(*this, what, &allowed);
}

void Node::require_unique_keys(std::string_view what) const {
  if (!is_map()) fail(std::string(what) + ": expected a map");
  check_keys<std::vector<std::string>>(*this, what, nullptr);
}

void Node::require_list(std::string_view what) const {
  if (!is_list()) fail(std::string(what) + ": expected a list");
}

Node Node::required(std::string_view key) const {
  Node n = (*this)[key];
  if (!n) fail("missing required key '" + std::string(key) + "'");
  return n;
}

void Node::type_error(std::string_view what, const char* type) const {
  if (!is_scalar()) fail(std::string(what) + ": expected a scalar");
  std::string why = std::string(what) + ": cannot read '" + text() + "' as " + type;
  if (is_quoted()) why += " (quoted: a string)";
  fail(why);
}

template <>
bool Node::as<bool>(std::string_view what) const {
  bool b = false;
  if (!is_scalar() || is_quoted() || !parse_bool(text(), &b)) {
    type_error(what, "a boolean (true or false: YAML 1.2)");
  }
  return b;
}

template <>
std::int64_t Node::as<std::int64_t>(std::string_view what) const {
  std::int64_t i = 0;
  if (!is_scalar() || is_quoted() || !parse_int(text(), &i)) type_error(what, "an integer");
  return i;
}

template <>
int Node::as<int>(std::string_view what) const {
  const std::int64_t i = as<std::int64_t>(what);
  if (i < std::numeric_limits<int>::min() || i > std::numeric_limits<int>::max()) {
    type_error(what, "an integer");
  }
  return static_cast<int>(i);
}

template <>
std::uint64_t Node::as<std::uint64_t>(std::string_view what) const {
  std::uint64_t u = 0;
  if (!is_scalar() || is_quoted() || !parse_uint(text(), &u)) {
    type_error(what, "a non-negative integer");
  }
  return u;
}

template <>
double Node::as<double>(std::string_view what) const {
  double d = 0.0;
  if (!is_scalar() || is_quoted() || !parse_double(text(), &d)) type_error(what, "a number");
  return d;
}

template <>
std::string Node::as<std::string>(std::string_view what) const {
  if (!is_scalar()) fail(std::string(what) + ": expected a scalar");
  return text();
}

double Node::number_in(std::string_view key, double fallback, double lo, double hi) const {
  const Node n = (*this)[key];
  if (!n) return fallback;
  const double v = n.as<double>(key);
  if (v < lo || v > hi) {
    n.fail(std::string(key) + ": " + n.text() + " is outside [" + std::to_string(lo) + ", " +
           std::to_string(hi) + "]");
  }
  return v;
}

std::string Node::existing_file(std::string_view what) const {
  namespace fs = std::filesystem;
  const std::string rel = as<std::string>(what);
  const fs::path p =
      fs::path(rel).is_absolute() ? fs::path(rel) : fs::path(file()).parent_path() / rel;
  std::error_code ec;
  if (!fs::exists(p, ec) || ec) {
    fail(std::string(what) + ": file '" + p.string() + "' not found");
  }
  const fs::path canonical = fs::weakly_canonical(p, ec);
  if (ec) fail(std::string(what) + ": cannot resolve '" + p.string() + "'");
  return canonical.string();
}

void read_numbers(const Node& node, double* out, std::size_t count, const std::string& what,
                  const char* shape) {
  if (!node.is_list() || node.size() != count) node.fail(what + ": expected " + shape);
  for (std::size_t i = 0; i < count; ++i)
    out[i] = node[i].as<double>(what);
}

std::string Node::emit_with(std::string_view key, const std::string& value) const {
  if (!is_map()) fail("expected a map");
  YAML::Node copy = YAML::Clone(d_->node);
  copy[std::string(key)] = value;
  YAML::Emitter emit;
  emit << copy;
  return emit.c_str();
}

// ---- StructReader -------------------------------------------------------------------------

StructReader::StructReader(Node map, std::string path, Places* places)
    : map_(std::move(map)), path_(std::move(path)), places_(places) {}

std::string StructReader::qualified(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

Node StructReader::claim(std::string_view key) {
  claimed_.emplace_back(key);
  Node v = map_[key];
  if (v && places_ != nullptr) (*places_)[qualified(key)] = v.where();
  return v;
}

void StructReader::finish() const {
  check_keys(map_, path_, &claimed_);
}

void StructReader::check_range(const Node& v, double value, Range range, const std::string& what) {
  if (value < range.lo || value > range.hi) {
    v.fail(what + ": " + v.text() + " is outside [" + std::to_string(range.lo) + ", " +
           std::to_string(range.hi) + "]");
  }
}

}  // namespace msh::config
