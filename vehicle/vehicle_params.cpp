#include "vehicle/vehicle_params.hpp"

#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace msh::vehicle {
namespace {

std::string where(const std::string& source, const YAML::Mark& m) {
  std::ostringstream s;
  s << source;
  if (m.line >= 0) s << ':' << (m.line + 1) << ':' << (m.column + 1);
  return s.str();
}

[[noreturn]] void fail(const std::string& source, const YAML::Node& n, const std::string& what) {
  throw ParamError(where(source, n.Mark()) + ": " + what);
}

/// Where each key path ("rotor.radius") was read, for locating validation errors.
using MarkMap = std::map<std::string, YAML::Mark>;

/// Reads the keys of one YAML map into fields; every key must be claimed by a handler.
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string source, std::string path, MarkMap* marks)
      : node_(node), source_(std::move(source)), path_(std::move(path)), marks_(marks) {
    if (!node_.IsMap()) fail(source_, node_, "'" + path_ + "' must be a map");
  }

  void scalar(const std::string& key, double* out) {
    claim(key, [&](const YAML::Node& v) { *out = as_double(v, key); });
  }
  void integer(const std::string& key, int* out) {
    claim(key, [&](const YAML::Node& v) {
      try {
        if (!v.IsScalar()) throw YAML::Exception(v.Mark(), "");
        *out = v.as<int>();
      } catch (const YAML::Exception&) {
        fail(source_, v, "'" + qualified(key) + "' must be an integer");
      }
    });
  }
  void text(const std::string& key, std::string* out) {
    claim(key, [&](const YAML::Node& v) {
      if (!v.IsScalar()) fail(source_, v, "'" + qualified(key) + "' must be a string");
      *out = v.as<std::string>();
    });
  }
  void vec3(const std::string& key, Eigen::Vector3d* out) {
    claim(key, [&](const YAML::Node& v) { *out = as_vec3(v, qualified(key)); });
  }
  void map(const std::string& key, const std::function<void(MapReader&)>& body) {
    claim(key, [&](const YAML::Node& v) {
      MapReader sub(v, source_, qualified(key), marks_);
      body(sub);
      sub.finish();
    });
  }
  void list(const std::string& key, const std::function<void(const YAML::Node&)>& body) {
    claim(key, [&](const YAML::Node& v) {
      if (!v.IsSequence()) fail(source_, v, "'" + qualified(key) + "' must be a list");
      body(v);
    });
  }
  /// Rejects the keys no handler claimed.
  void finish() const {
    for (const auto& kv : node_) {
      const auto k = kv.first.as<std::string>();
      if (!claimed_.contains(k)) {
        fail(source_, kv.first, "unknown key '" + qualified(k) + "'");
      }
    }
  }
  /// Claims key and returns its node (null when absent).
  YAML::Node take(const std::string& key) {
    claimed_.insert(key);
    return node_[key];
  }
  [[nodiscard]] const std::string& source() const { return source_; }
  [[nodiscard]] std::string qualified(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  double as_double(const YAML::Node& v, const std::string& key) const {
    try {
      if (!v.IsScalar()) throw YAML::Exception(v.Mark(), "");
      const double d = v.as<double>();
      if (!std::isfinite(d)) throw YAML::Exception(v.Mark(), "");
      return d;
    } catch (const YAML::Exception&) {
      fail(source_, v, "'" + qualified(key) + "' must be a finite number");
    }
  }
  Eigen::Vector3d as_vec3(const YAML::Node& v, const std::string& what) const {
    if (!v.IsSequence() || v.size() != 3) fail(source_, v, "'" + what + "' must be [x, y, z]");
    Eigen::Vector3d r;
    for (std::size_t i = 0; i < 3; ++i)
      r[static_cast<int>(i)] = as_double(v[i], what);
    return r;
  }

 private:
  void claim(const std::string& key, const std::function<void(const YAML::Node&)>& f) {
    claimed_.insert(key);
    const YAML::Node v = node_[key];
    if (v) {
      if (marks_ != nullptr) (*marks_)[qualified(key)] = v.Mark();
      f(v);
    }
  }
  YAML::Node node_;
  std::string source_;
  std::string path_;
  std::set<std::string> claimed_;
  MarkMap* marks_ = nullptr;
};

void read_all(VehicleParams* p, MapReader& r) {
  r.text("name", &p->name);
  if (const YAML::Node cfg = r.take("configuration")) {
    const std::string config = cfg.IsScalar() ? cfg.as<std::string>() : std::string();
    if (config == "multirotor") {
      p->configuration = VehicleParams::Configuration::kMultirotor;
    } else if (config == "coaxial") {
      p->configuration = VehicleParams::Configuration::kCoaxial;
    } else {
      fail(r.source(), cfg, "configuration must be 'multirotor' or 'coaxial'");
    }
  }
  r.scalar("mass", &p->mass);
  r.vec3("inertia", &p->inertia);
  r.scalar("drag_area", &p->drag_area);
  r.scalar("avionics_power", &p->avionics_power);
  r.scalar("max_cyclic_moment_per_thrust", &p->max_cyclic_moment_per_thrust);
  r.scalar("cyclic_time_constant", &p->cyclic_time_constant);
  r.scalar("site_elevation", &p->site_elevation);
  r.list("rotors", [&](const YAML::Node& seq) {
    p->rotors.clear();
    for (const auto& item : seq) {
      RotorPlacement rp;
      MapReader m(item, r.source(), r.qualified("rotors[]"), nullptr);
      m.vec3("position", &rp.position_B);
      m.integer("spin", &rp.spin);
      m.finish();
      if (rp.spin != 1 && rp.spin != -1) fail(r.source(), item, "rotor spin must be +1 or -1");
      p->rotors.push_back(rp);
    }
  });
  r.map("rotor", [&](MapReader& m) {
    auto& a = p->rotor;
    m.scalar("radius", &a.radius);
    m.scalar("solidity", &a.solidity);
    m.scalar("thrust_coefficient", &a.thrust_coefficient);
    m.scalar("profile_drag_coefficient", &a.profile_drag_coefficient);
    m.scalar("induced_power_factor", &a.induced_power_factor);
    m.scalar("motor_time_constant", &a.motor_time_constant);
    m.scalar("min_speed", &a.min_speed);
    m.scalar("idle_speed", &a.idle_speed);
    m.scalar("max_speed", &a.max_speed);
    m.scalar("motor_esc_efficiency", &a.motor_esc_efficiency);
  });
  r.map("battery", [&](MapReader& m) {
    auto& b = p->battery;
    m.scalar("capacity_ah", &b.capacity_ah);
    m.scalar("full_voltage", &b.full_voltage);
    m.scalar("exp_voltage", &b.exp_voltage);
    m.scalar("exp_capacity_ah", &b.exp_capacity_ah);
    m.scalar("nominal_voltage", &b.nominal_voltage);
    m.scalar("nominal_capacity_ah", &b.nominal_capacity_ah);
    m.scalar("nominal_current", &b.nominal_current);
    m.scalar("resistance", &b.resistance);
    m.scalar("filter_time_constant", &b.filter_time_constant);
    m.scalar("cutoff_voltage", &b.cutoff_voltage);
    m.integer("cells_series", &b.cells_series);
    m.integer("cells_parallel", &b.cells_parallel);
    m.scalar("initial_soc", &b.initial_soc);
  });
  r.map("controller", [&](MapReader& m) {
    auto& c = p->controller;
    m.scalar("pos_p_xy", &c.pos_p_xy);
    m.scalar("pos_p_z", &c.pos_p_z);
    m.scalar("vel_p_xy", &c.vel_p_xy);
    m.scalar("vel_i_xy", &c.vel_i_xy);
    m.scalar("vel_d_xy", &c.vel_d_xy);
    m.scalar("vel_p_z", &c.vel_p_z);
    m.scalar("vel_i_z", &c.vel_i_z);
    m.scalar("vel_d_z", &c.vel_d_z);
    m.scalar("max_vel_xy", &c.max_vel_xy);
    m.scalar("max_vel_up", &c.max_vel_up);
    m.scalar("max_vel_down", &c.max_vel_down);
    m.scalar("max_tilt", &c.max_tilt);
    m.scalar("att_p", &c.att_p);
    m.scalar("att_p_yaw", &c.att_p_yaw);
    m.scalar("max_rate_xy", &c.max_rate_xy);
    m.scalar("max_rate_yaw", &c.max_rate_yaw);
    m.scalar("rate_p", &c.rate_p);
    m.scalar("rate_i", &c.rate_i);
    m.scalar("rate_d", &c.rate_d);
    m.scalar("rate_p_yaw", &c.rate_p_yaw);
    m.scalar("rate_i_yaw", &c.rate_i_yaw);
    m.scalar("land_speed", &c.land_speed);
    m.scalar("takeoff_altitude", &c.takeoff_altitude);
    m.scalar("takeoff_speed", &c.takeoff_speed);
    m.scalar("offboard_loss_timeout", &c.offboard_loss_timeout);
    m.scalar("offboard_min_rate", &c.offboard_min_rate);
    m.scalar("offboard_loss_land_delay", &c.offboard_loss_land_delay);
    m.scalar("disarm_land_delay", &c.disarm_land_delay);
    m.scalar("arm_min_soc", &c.arm_min_soc);
    m.scalar("arm_min_confidence", &c.arm_min_confidence);
    m.scalar("battery_critical_soc", &c.battery_critical_soc);
    m.scalar("land_vz_max", &c.land_vz_max);
    m.scalar("land_vxy_max", &c.land_vxy_max);
    m.scalar("land_low_thrust", &c.land_low_thrust);
    m.scalar("land_trigger_time", &c.land_trigger_time);
  });
  r.map("estimator", [&](MapReader& m) {
    auto& e = p->estimator;
    m.scalar("update_rate", &e.update_rate);
    m.scalar("drift_per_sqrt_m", &e.drift_per_sqrt_m);
    m.scalar("vertical_drift_ratio", &e.vertical_drift_ratio);
    m.scalar("velocity_noise", &e.velocity_noise);
    m.scalar("fix_interval", &e.fix_interval);
    m.scalar("fix_sigma", &e.fix_sigma);
    m.scalar("initial_sigma", &e.initial_sigma);
    m.scalar("confidence_sigma", &e.confidence_sigma);
    m.scalar("init_time", &e.init_time);
  });
  r.map("lrf", [&](MapReader& m) {
    auto& l = p->lrf;
    m.scalar("min_range", &l.min_range);
    m.scalar("max_range", &l.max_range);
    m.scalar("noise_sigma", &l.noise_sigma);
    m.scalar("noise_per_m", &l.noise_per_m);
    m.scalar("dropout_probability", &l.dropout_probability);
    m.vec3("position", &l.position_B);
    m.scalar("tilt", &l.tilt);
    m.scalar("startup_time", &l.startup_time);
  });
  r.map("camera", [&](MapReader& m) {
    auto& c = p->camera;
    m.integer("width", &c.width);
    m.integer("height", &c.height);
    m.scalar("fx", &c.fx);
    m.scalar("fy", &c.fy);
    m.scalar("cx", &c.cx);
    m.scalar("cy", &c.cy);
    m.scalar("tilt", &c.tilt);
    m.vec3("position", &c.position_B);
    m.scalar("max_range", &c.max_range);
    m.scalar("range_sigma_per_m", &c.range_sigma_per_m);
    m.scalar("hole_probability", &c.hole_probability);
  });
  r.map("gear", [&](MapReader& m) {
    auto& g = p->gear;
    m.list("feet", [&](const YAML::Node& seq) {
      g.feet_B.clear();
      for (const auto& item : seq)
        g.feet_B.push_back(m.as_vec3(item, m.qualified("feet[]")));
    });
    m.scalar("foot_radius", &g.foot_radius);
    m.vec3("body_size", &g.body_size);
    m.scalar("friction", &g.friction);
    m.scalar("max_impact_speed", &g.max_impact_speed);
    m.scalar("max_horizontal_speed", &g.max_horizontal_speed);
    m.scalar("max_touchdown_tilt", &g.max_touchdown_tilt);
    m.scalar("tipover_tilt", &g.tipover_tilt);
  });
  r.map("wind", [&](MapReader& m) {
    m.vec3("mean", &p->wind.mean_W);
    m.scalar("gust_sigma", &p->wind.gust_sigma);
    m.scalar("gust_time_constant", &p->wind.gust_time_constant);
  });
}

/// Names the file, and the line:col of `path` (or of its enclosing map) when it was read.
struct Locator {
  const std::string& source;
  const MarkMap* marks = nullptr;
};

void require(bool ok, const Locator& loc, const std::string& path, const std::string& what) {
  if (ok) return;
  if (loc.marks != nullptr) {
    for (std::string p = path; !p.empty();) {
      const auto it = loc.marks->find(p);
      if (it != loc.marks->end()) throw ParamError(where(loc.source, it->second) + ": " + what);
      const auto dot = p.rfind('.');
      p = dot == std::string::npos ? std::string() : p.substr(0, dot);
    }
  }
  throw ParamError(loc.source + ": " + what);
}

void validate_located(const VehicleParams& v, const Locator& loc);

}  // namespace

void VehicleParams::validate(const std::string& source) const {
  validate_located(*this, Locator{source, nullptr});
}

namespace {
void validate_located(const VehicleParams& v, const Locator& loc) {
  const auto& [name, configuration, mass, inertia, drag_area, avionics_power, cyclic_m, cyclic_t,
               site, rotors, rotor, battery, controller, estimator, lrf, camera, gear, wind] = v;
  (void)name;
  (void)cyclic_m;
  (void)cyclic_t;
  (void)site;
  (void)controller;
  require(mass > 0.0, loc, "mass", "mass must be > 0");
  require(inertia.minCoeff() > 0.0, loc, "inertia", "inertia must be > 0");
  require(drag_area >= 0.0, loc, "drag_area", "drag_area must be >= 0");
  require(avionics_power >= 0.0, loc, "avionics_power", "avionics_power must be >= 0");
  require(!rotors.empty() && rotors.size() <= 8, loc, "rotors", "need 1..8 rotors");
  if (configuration == VehicleParams::Configuration::kCoaxial) {
    require(rotors.size() == 2, loc, "rotors", "a coaxial vehicle has exactly 2 rotors");
    require(rotors[0].spin != rotors[1].spin, loc, "rotors", "coaxial rotors must counter-rotate");
  } else {
    require(rotors.size() >= 4, loc, "rotors", "a multirotor needs at least 4 rotors");
  }
  require(rotor.radius > 0.0 && rotor.solidity > 0.0 && rotor.thrust_coefficient > 0.0, loc,
          "rotor.radius", "rotor radius, solidity and thrust_coefficient must be > 0");
  require(rotor.profile_drag_coefficient >= 0.0 && rotor.induced_power_factor >= 1.0, loc,
          "rotor.profile_drag_coefficient",
          "rotor profile_drag_coefficient >= 0 and induced_power_factor >= 1 required");
  require(rotor.motor_time_constant > 0.0, loc, "rotor.motor_time_constant",
          "rotor.motor_time_constant must be > 0");
  require(rotor.min_speed >= 0.0 && rotor.idle_speed >= rotor.min_speed &&
              rotor.max_speed > rotor.idle_speed,
          loc, "rotor.max_speed",
          "rotor speeds must satisfy 0 <= min_speed <= idle_speed < max_speed");
  require(rotor.motor_esc_efficiency > 0.0 && rotor.motor_esc_efficiency <= 1.0, loc,
          "rotor.motor_esc_efficiency", "rotor.motor_esc_efficiency must be in (0, 1]");
  const auto& b = battery;
  require(b.capacity_ah > 0.0 && b.exp_capacity_ah > 0.0 &&
              b.exp_capacity_ah < b.nominal_capacity_ah && b.nominal_capacity_ah < b.capacity_ah,
          loc, "battery.capacity_ah",
          "battery capacities must satisfy 0 < exp < nominal < capacity");
  require(b.full_voltage > b.exp_voltage && b.exp_voltage > b.nominal_voltage &&
              b.nominal_voltage > b.cutoff_voltage && b.cutoff_voltage > 0.0,
          loc, "battery.full_voltage",
          "battery voltages must satisfy full > exp > nominal > cutoff > 0");
  require(b.resistance > 0.0 && b.filter_time_constant > 0.0 && b.nominal_current > 0.0, loc,
          "battery.resistance",
          "battery resistance, filter_time_constant, nominal_current must be > 0");
  require(b.cells_series >= 1 && b.cells_parallel >= 1, loc, "battery.cells_series",
          "battery cell counts must be >= 1");
  require(b.initial_soc > 0.0 && b.initial_soc <= 1.0, loc, "battery.initial_soc",
          "battery.initial_soc in (0, 1]");
  require(estimator.update_rate > 0.0, loc, "estimator.update_rate",
          "estimator.update_rate must be > 0");
  require(estimator.init_time >= 0.0, loc, "estimator.init_time",
          "estimator.init_time must be >= 0");
  require(lrf.startup_time >= 0.0, loc, "lrf.startup_time", "lrf.startup_time must be >= 0");
  require(lrf.min_range >= 0.0 && lrf.max_range > lrf.min_range, loc, "lrf.max_range",
          "lrf ranges must satisfy 0 <= min_range < max_range");
  require(camera.width > 0 && camera.height > 0 && camera.fx > 0.0 && camera.fy > 0.0, loc,
          "camera.width", "camera width, height, fx, fy must be > 0");
  require(camera.hole_probability >= 0.0 && camera.hole_probability <= 1.0, loc,
          "camera.hole_probability", "camera.hole_probability in [0, 1]");
  require(lrf.dropout_probability >= 0.0 && lrf.dropout_probability <= 1.0, loc,
          "lrf.dropout_probability", "lrf.dropout_probability in [0, 1]");
  require(gear.feet_B.size() >= 3, loc, "gear.feet", "gear needs at least 3 feet");
  require(controller.offboard_loss_timeout > 0.0 && controller.offboard_min_rate > 0.0, loc,
          "controller.offboard_loss_timeout", "controller offboard timeouts must be > 0");
  require(wind.gust_sigma >= 0.0 && wind.gust_time_constant > 0.0, loc, "wind.gust_sigma",
          "wind.gust_sigma >= 0 and wind.gust_time_constant > 0 required");
}
}  // namespace

void apply_vehicle_overrides(VehicleParams* params, const YAML::Node& overrides,
                             const std::string& source) {
  if (!overrides || overrides.IsNull()) return;
  // All or nothing: work on a copy, so a bad override leaves *params untouched.
  VehicleParams merged = *params;
  MarkMap marks;
  MapReader r(overrides, source, "", &marks);
  read_all(&merged, r);
  r.finish();
  validate_located(merged, Locator{source, &marks});
  *params = std::move(merged);
}

VehicleParams load_vehicle_params(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ParamError(path + ": cannot open vehicle parameter file");
  } catch (const YAML::ParserException& e) {
    throw ParamError(where(path, e.mark) + ": " + e.msg);
  }
  VehicleParams p;
  apply_vehicle_overrides(&p, root, path);
  if (root.IsNull()) throw ParamError(path + ": empty vehicle parameter file");
  return p;
}

std::string preset_path(const std::string& source_dir, const std::string& preset) {
  return source_dir + "/vehicle/data/" + preset + ".yaml";
}

}  // namespace msh::vehicle
