#include "montecarlo/distribution.hpp"

#include <algorithm>
#include <cmath>

#include "scenarios/yaml_checker.hpp"

namespace msh::montecarlo {

Distribution Distribution::constant(double v) {
  Distribution d;
  d.a_ = v;
  return d;
}

Distribution Distribution::parse(const scenarios::YamlChecker& yc, const YAML::Node& node,
                                 const std::string& what) {
  Distribution d;
  if (node.IsScalar()) {
    d.a_ = yc.as<double>(node, what);
    return d;
  }
  yc.require_map(node, what,
                 {"constant", "uniform", "uniform_int", "normal", "exponential", "clamp"});
  int forms = 0;
  auto pair = [&](const char* key) {
    const YAML::Node p = node[key];
    if (!p.IsSequence() || p.size() != 2) yc.fail(p, what + "." + key + ": expected [a, b]");
    d.a_ = yc.as<double>(p[0], what + "." + key);
    d.b_ = yc.as<double>(p[1], what + "." + key);
    ++forms;
  };
  if (node["constant"]) {
    d.kind_ = Kind::kConstant;
    d.a_ = yc.as<double>(node["constant"], what + ".constant");
    ++forms;
  }
  if (node["uniform"]) {
    d.kind_ = Kind::kUniform;
    pair("uniform");
    if (!(d.b_ >= d.a_)) yc.fail(node["uniform"], what + ".uniform: need lo <= hi");
  }
  if (node["uniform_int"]) {
    d.kind_ = Kind::kUniformInt;
    pair("uniform_int");
    if (d.a_ != std::floor(d.a_) || d.b_ != std::floor(d.b_) || d.b_ < d.a_) {
      yc.fail(node["uniform_int"], what + ".uniform_int: need integers lo <= hi");
    }
  }
  if (node["normal"]) {
    d.kind_ = Kind::kNormal;
    pair("normal");
    if (!(d.b_ >= 0.0)) yc.fail(node["normal"], what + ".normal: sigma must be >= 0");
  }
  if (node["exponential"]) {
    d.kind_ = Kind::kExponential;
    d.a_ = yc.as<double>(node["exponential"], what + ".exponential");
    if (!(d.a_ > 0.0)) yc.fail(node["exponential"], what + ".exponential: rate must be > 0");
    ++forms;
  }
  if (forms != 1) {
    yc.fail(node, what +
                      ": give exactly one of constant, uniform, uniform_int, normal, "
                      "exponential");
  }
  if (const YAML::Node c = node["clamp"]) {
    if (!c.IsSequence() || c.size() != 2) yc.fail(c, what + ".clamp: expected [lo, hi]");
    d.clamp_lo_ = yc.as<double>(c[0], what + ".clamp");
    d.clamp_hi_ = yc.as<double>(c[1], what + ".clamp");
    if (d.clamp_hi_ < d.clamp_lo_) yc.fail(c, what + ".clamp: need lo <= hi");
  }
  return d;
}

double Distribution::draw(engine::Rng& rng) const {
  double v = 0.0;
  switch (kind_) {
    case Kind::kConstant:
      v = a_;
      break;
    case Kind::kUniform:
      v = rng.uniform(a_, b_);
      break;
    case Kind::kUniformInt:
      v = static_cast<double>(
          rng.uniform_int(static_cast<std::int64_t>(a_), static_cast<std::int64_t>(b_)));
      break;
    case Kind::kNormal:
      v = rng.normal(a_, b_);
      break;
    case Kind::kExponential:
      v = rng.exponential(a_);
      break;
  }
  return std::clamp(v, clamp_lo_, clamp_hi_);
}

Choice Choice::parse(const scenarios::YamlChecker& yc, const YAML::Node& names,
                     const YAML::Node& weights, const std::string& what) {
  Choice c;
  if (!names || !names.IsSequence() || names.size() == 0) {
    yc.fail(names ? names : YAML::Node(), what + ": expected a non-empty list");
  }
  for (const auto& n : names)
    c.names.push_back(yc.as<std::string>(n, what));
  if (weights.IsDefined() && !weights.IsNull()) {
    if (!weights.IsSequence() || weights.size() != names.size()) {
      yc.fail(weights, what + " weights: expected one weight per name");
    }
    for (const auto& w : weights) {
      const double x = yc.as<double>(w, what + " weights");
      if (!(x >= 0.0)) yc.fail(w, what + " weights: must be >= 0");
      c.weights.push_back(x);
    }
  } else {
    c.weights.assign(c.names.size(), 1.0);
  }
  return c;
}

}  // namespace msh::montecarlo
