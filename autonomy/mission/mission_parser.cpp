#include "autonomy/mission/mission_parser.hpp"

#include <utility>

#include "autonomy/mission/plan_document.hpp"
#include "autonomy/mission/plan_format_msh.hpp"
#include "autonomy/mission/plan_writer.hpp"
#include "autonomy/mission/qgc_plan_import.hpp"
#include "config/join_lines.hpp"
#include "config/reader.hpp"

namespace msh::autonomy {

namespace {

using plan_detail::PlanDocument;

std::string read_file(const std::string& path) {
  try {
    return config::read_text_file(path, "mission plan");
  } catch (const config::InputError& e) {
    throw MissionError({e.what()});
  }
}

}  // namespace

MissionError::MissionError(std::vector<std::string> errors)
    : msh::config::InputError(config::join_lines(errors)), errors_(std::move(errors)) {}

MissionPlan MissionParser::parse_yaml(std::string_view text, std::string_view source) {
  PlanDocument doc;
  doc.source = std::string(source);
  plan_detail::load_yaml(text, &doc);
  return plan_detail::read_msh_plan(&doc);
}

MissionPlan MissionParser::parse_json(std::string_view text, std::string_view source) {
  PlanDocument doc;
  doc.source = std::string(source);
  plan_detail::load_json(text, &doc);
  return plan_detail::read_msh_plan(&doc);
}

MissionPlan MissionParser::parse_qgc_plan(std::string_view text, std::string_view source) {
  PlanDocument doc;
  doc.source = std::string(source);
  plan_detail::load_json(text, &doc);
  return plan_detail::import_qgc_plan(&doc);
}

MissionPlan MissionParser::load_file(const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  if (ext != ".plan" && ext != ".json" && ext != ".yaml" && ext != ".yml") {
    throw MissionError({path + ": unknown mission plan extension (expected .plan, .json, .yaml)"});
  }
  const std::string text = read_file(path);
  if (ext == ".plan") return parse_qgc_plan(text, path);
  if (ext == ".json") return parse_json(text, path);
  return parse_yaml(text, path);
}

std::string MissionParser::to_yaml(const MissionPlan& plan) {
  return plan_detail::write_plan_yaml(plan);
}

}  // namespace msh::autonomy
