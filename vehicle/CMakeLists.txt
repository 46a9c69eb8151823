# msh_vehicle: ODE multirotor on Mars, rotor power, battery, PX4-like flight controller,
# estimator model, LRF and camera models, faults as data. ODE stays private (pimpl).
find_package(PkgConfig REQUIRED)
# Debian's libode-dev is built in double precision (ode.pc: precision=dDOUBLE, and
# ode/precision.h defaults to dDOUBLE); vehicle_sim.cpp static_asserts dReal == double.
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
msh_library(msh_vehicle vehicle
  SOURCES mars_atmosphere.cpp wind_model.cpp vehicle_params.cpp rotor_model.cpp motor_array.cpp battery.cpp fuel_gauge.cpp power_budget.cpp
          fault_table.cpp estimator_model.cpp range_finder.cpp depth_camera.cpp
          land_detector.cpp flight_controller.cpp ode_terrain.cpp vehicle_sim.cpp
  DEPS msh_config msh_engine msh_terrain Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::ODE)
