#pragma once

namespace msh::vehicle {

/// Mars surface gravity [m/s^2] (NASA GSFC Mars Fact Sheet, D. R. Williams: 3.71 m/s^2
/// equatorial; 3.721 m/s^2 is the commonly used mean value, e.g. Grip et al. 2019).
inline constexpr double kMarsGravity = 3.721;

/// Air state at one altitude.
struct AirState {
  double temperature = 0.0;  // [K]
  double pressure = 0.0;     // [Pa]
  double density = 0.0;      // [kg/m^3]
};

/// NASA Glenn Research Center's Mars atmosphere curve fit (Benson, "Mars Atmosphere Model -
/// Metric Units", grc.nasa.gov/www/k-12/airplane/atmosmrm.html), fitted to Mars Global
/// Surveyor data (April 1996):
///   h < 7000 m:  T = -31 - 0.000998 h [deg C];  h >= 7000 m: T = -23.4 - 0.00222 h [deg C]
///   p = 0.699 exp(-0.00009 h) [kPa];  rho = p / (0.1921 (T + 273.1)) [kg/m^3]
/// with h the altitude above the areoid [m].
AirState mars_air(double altitude);

}  // namespace msh::vehicle
