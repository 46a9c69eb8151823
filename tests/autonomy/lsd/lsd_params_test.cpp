#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "autonomy/lsd/landing_site_manager.hpp"
#include "autonomy/lsd/lsd_params.hpp"

namespace msh::autonomy::lsd {
namespace {

std::string error_of(const LsdParams& p) {
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(LsdParams, DefaultsAreValid) {
  EXPECT_NO_THROW(LsdParams{}.validate());
}

TEST(LsdParams, BadValuesAreRejectedByName) {
  LsdParams p;
  p.footprint_radius = -1.0;
  EXPECT_NE(error_of(p).find("footprint_radius"), std::string::npos);
  p = LsdParams{};
  p.max_slope = 2.0;  // > pi/2
  EXPECT_NE(error_of(p).find("max_slope"), std::string::npos);
  p = LsdParams{};
  p.map_cells = 127;  // odd
  EXPECT_NE(error_of(p).find("map_cells"), std::string::npos);
  p = LsdParams{};
  p.min_coverage = 0.0;
  EXPECT_NE(error_of(p).find("min_coverage"), std::string::npos);
  p = LsdParams{};
  p.max_roughness = std::nan("");
  EXPECT_NE(error_of(p).find("max_roughness"), std::string::npos);
  p = LsdParams{};
  p.footprint_radius = 10.0;  // larger than a quarter of the 25.6 m fine layer
  EXPECT_NE(error_of(p).find("footprint_radius"), std::string::npos);
  p = LsdParams{};
  p.weight_clearance = p.weight_slope = p.weight_roughness = p.weight_uncertainty = 0.0;
  EXPECT_NE(error_of(p).find("weight"), std::string::npos);
  p = LsdParams{};
  p.max_point_sigma = 0.001;  // below min_point_sigma
  EXPECT_NE(error_of(p).find("max_point_sigma"), std::string::npos);
}

TEST(LsdParams, ManagerRefusesBadParams) {
  LsdParams p;
  p.max_sites = 0;
  EXPECT_THROW(LandingSiteManager{p}, std::invalid_argument);
}

}  // namespace
}  // namespace msh::autonomy::lsd
