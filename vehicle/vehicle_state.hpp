#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/sim_time.hpp"

namespace msh::vehicle {

/// Ground truth of the rigid body, world ENU / body FLU. Only the simulator and the outcome
/// classifier may read it; the flight controller and the autonomy see StateEstimate.
struct TruthState {
  engine::SimTime stamp;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();             // centre of mass [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();             // [m/s]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  // body to world
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();         // body rates [rad/s]
};

/// What the state estimator (xVIO-like) outputs and the flight controller flies on.
struct StateEstimate {
  engine::SimTime stamp;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();             // [m]
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();             // [m/s]
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  // body to world
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();         // gyro rates [rad/s]
  double position_sigma = 0.0;  // 1-sigma horizontal position uncertainty (radial) [m]
  double confidence = 1.0;      // 1 good .. 0 lost [-]
  double innovation = 0.0;      // normalised innovation of the latest update [-]
  bool valid = false;
};

/// Offsets added to what the ground-truth accessors report (truth().p_W,
/// battery_truth().state_of_charge), never to what the models compute with. The onboard-only
/// test (tests/integration/trial_test.cpp, Trial.AutonomyIsBlindToTruth) sets them and shows
/// that the autonomy, and everything but the verdicts, does not change.
struct TruthReportOffset {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // [m]
  double state_of_charge = 0.0;                        // [-]
};

}  // namespace msh::vehicle
