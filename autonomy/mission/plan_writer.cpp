#include "autonomy/mission/plan_writer.hpp"

#include <sstream>

#include "autonomy/mission/plan_document.hpp"

namespace msh::autonomy::plan_detail {

namespace {

std::string quote(const std::string& s) {
  return json(s).dump(-1, ' ', false, json::error_handler_t::replace);
}

/// The reference a waypoint is written with: its own, except datum without a home (whose
/// altitude the file's z would need), which is written above home (p_W.z is that already).
AltitudeReference written_reference(const MissionPlan& plan, AltitudeReference ref) {
  return ref == AltitudeReference::kDatum && !plan.home ? AltitudeReference::kHome : ref;
}

/// The z written for `wp` under reference `ref` (datum: above home plus the home's altitude).
double written_z(const MissionPlan& plan, const Waypoint& wp, AltitudeReference ref) {
  return ref == AltitudeReference::kDatum ? wp.p_W.z() + plan.home->alt_m : wp.p_W.z();
}

}  // namespace

std::string write_plan_yaml(const MissionPlan& plan) {
  std::ostringstream o;
  o << "version: 1\n";
  if (!plan.name.empty()) o << "name: " << quote(plan.name) << "\n";
  o << "datum: " << plan.datum << "\n";
  if (plan.home) {
    o << "home: {lat: " << fmt(plan.home->lat_deg) << ", lon: " << fmt(plan.home->lon_deg)
      << ", alt: " << fmt(plan.home->alt_m) << "}\n";
  }
  const AltitudeReference plan_ref = written_reference(plan, plan.default_altitude_ref);
  o << "defaults: {speed: " << fmt(plan.default_speed_mps)
    << ", acceptance_radius: " << fmt(plan.default_acceptance_radius_m);
  if (plan_ref != AltitudeReference::kHome)
    o << ", altitude_reference: " << altitude_reference_name(plan_ref);
  o << "}\n";
  o << "waypoints:\n";
  for (const Waypoint& wp : plan.waypoints) {
    o << "  - id: " << quote(wp.id) << "\n    action: " << waypoint_kind_name(wp.kind) << "\n";
    switch (wp.kind) {
      case WaypointKind::kTakeoff:
      case WaypointKind::kWaypoint: {
        const AltitudeReference ref = written_reference(plan, wp.altitude_ref);
        o << "    x: " << fmt(wp.p_W.x()) << "\n    y: " << fmt(wp.p_W.y())
          << "\n    z: " << fmt(written_z(plan, wp, ref)) << "\n";
        if (ref != plan_ref)
          o << "    altitude_reference: " << altitude_reference_name(ref) << "\n";
        break;
      }
      case WaypointKind::kLand:
        o << "    x: " << fmt(wp.p_W.x()) << "\n    y: " << fmt(wp.p_W.y()) << "\n";
        break;
      case WaypointKind::kReturnToLaunch:
        break;
    }
    o << "    speed: " << fmt(wp.speed_mps)
      << "\n    acceptance_radius: " << fmt(wp.acceptance_radius_m) << "\n";
    if (wp.yaw_rad) o << "    heading_deg: " << fmt(yaw_to_heading(*wp.yaw_rad)) << "\n";
    if (wp.tasks.empty()) continue;
    o << "    tasks:\n";
    for (const Task& t : wp.tasks) {
      o << "      - id: " << quote(t.id) << "\n";
      if (const auto* s = std::get_if<ScienceTask>(&t.payload)) {
        o << "        type: science\n        duration_s: " << fmt(s->duration_s) << "\n";
        if (!s->name.empty()) o << "        name: " << quote(s->name) << "\n";
        if (s->yaw_rad) o << "        heading_deg: " << fmt(yaw_to_heading(*s->yaw_rad)) << "\n";
      } else if (const auto* l = std::get_if<LandingSiteSearchTask>(&t.payload)) {
        o << "        type: landing_site_search\n        pattern: "
          << (l->pattern == SearchPattern::kSpiral ? "spiral" : "lawnmower")
          << "\n        radius: " << fmt(l->radius_m)
          << "\n        altitude: " << fmt(l->altitude_m)
          << "\n        spacing: " << fmt(l->spacing_m) << "\n";
      }
      if (t.condition) {
        const Condition& c = *t.condition;
        std::string v;
        if (const auto* b = std::get_if<bool>(&c.value)) {
          v = *b ? "true" : "false";
        } else if (const auto* i = std::get_if<std::int64_t>(&c.value)) {
          v = std::to_string(*i);
        } else if (const auto* d = std::get_if<double>(&c.value)) {
          v = fmt(*d);
          if (v.find_first_of(".eE") == std::string::npos) v += ".0";
        } else {
          v = quote(std::get<std::string>(c.value));
        }
        o << "        when: {key: " << quote(c.key) << ", op: \"" << Condition::op_name(c.op)
          << "\", value: " << v << "}\n";
      }
    }
  }
  return o.str();
}

}  // namespace msh::autonomy::plan_detail
