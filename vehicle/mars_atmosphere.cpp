#include "vehicle/mars_atmosphere.hpp"

#include <cmath>

namespace msh::vehicle {

AirState mars_air(double altitude) {
  const double t_c = altitude < 7000.0 ? -31.0 - 0.000998 * altitude : -23.4 - 0.00222 * altitude;
  const double p_kpa = 0.699 * std::exp(-0.00009 * altitude);
  AirState a;
  a.temperature = t_c + 273.1;
  a.pressure = p_kpa * 1000.0;
  a.density = p_kpa / (0.1921 * a.temperature);
  return a;
}

}  // namespace msh::vehicle
