#include <algorithm>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "sim_helpers.hpp"
#include "vehicle/estimator_model.hpp"

namespace msh::vehicle {
namespace {

using engine::SimTime;

/// Flies a straight line at 5 m/s for `seconds` and returns the final estimator; `each` sees
/// it after every step.
EstimatorModel fly(const EstimatorParams& p, std::uint64_t seed, double seconds,
                   const FaultTable& faults = FaultTable(),
                   const std::function<void(const EstimatorModel&, double)>& each = {}) {
  EstimatorModel e(p, seed);
  for (int k = 0; k <= static_cast<int>(seconds * 400); ++k) {
    TruthState t;
    t.stamp = SimTime::from_ns(2500000LL * k);
    t.p_W = Eigen::Vector3d(5.0 * t.stamp.seconds(), 0.0, 10.0);
    t.v_W = Eigen::Vector3d(5.0, 0.0, 0.0);
    e.step(t, faults);
    if (each) each(e, t.stamp.seconds());
  }
  return e;
}

TEST(Estimator, DriftGrowsWithSqrtOfDistance) {
  EstimatorParams p;
  p.drift_per_sqrt_m = 0.05;
  double sq = 0.0;
  const int trials = 200;
  for (int s = 0; s < trials; ++s) {
    const auto e = fly(p, 100 + s, 40.0);  // 200 m
    sq += e.error().head<2>().squaredNorm();
  }
  // E|e_xy|^2 = 2 k^2 d = 2 * 0.0025 * 200 = 1.0 m^2.
  EXPECT_NEAR(sq / trials, 1.0, 0.2);
  const auto e = fly(p, 1, 40.0);
  // The filter knows only the distance it measured: the visual displacements, noise included
  // (+1 % here), never the true path.
  EXPECT_NEAR(e.distance_flown(), 200.0, 3.0);
  EXPECT_NE(e.distance_flown(), 200.0);
  EXPECT_NEAR(e.estimate().position_sigma,
              std::sqrt(2.0 * (0.05 * 0.05 + 0.0025 * e.distance_flown())), 1e-3);
  EXPECT_LT(e.estimate().confidence, 1.0);
}

TEST(Estimator, MapFixesBoundTheDrift) {
  EstimatorParams p;
  p.drift_per_sqrt_m = 0.05;
  p.fix_interval = 5.0;
  p.fix_sigma = 0.2;
  double sq = 0.0;
  for (int s = 0; s < 100; ++s) {
    const auto e = fly(p, 300 + s, 40.0);
    EXPECT_GE(e.fix_count(), 7);  // every 5 s over 40 s
    EXPECT_LE(e.fix_count(), 8);
    sq += e.error().head<2>().squaredNorm();
  }
  // Bounded by the fix residual plus < 25 m of drift since: 2 (0.04 + 0.0025 * 25) = 0.205 m^2.
  EXPECT_LT(sq / 100.0, 0.3);
}

TEST(Estimator, HoverDoesNotDrift) {
  EstimatorParams p;
  EstimatorModel e(p, 5);
  for (int k = 0; k < 4000; ++k) {
    TruthState t;
    t.stamp = SimTime::from_ns(2500000LL * k);
    t.p_W = Eigen::Vector3d(1.0, 2.0, 3.0);
    e.step(t, FaultTable());
  }
  EXPECT_EQ(e.error().norm(), 0.0);
  EXPECT_TRUE(e.estimate().valid);
}

TEST(Estimator, NoStateDuringStaticInitialisation) {
  EstimatorParams p;
  p.init_time = 2.0;
  EstimatorModel e(p, 5);
  TruthState t;
  t.p_W = Eigen::Vector3d(1.0, 2.0, 3.0);
  double first_valid = -1.0;
  for (int k = 0; k < 1200; ++k) {  // 3 s at 400 Hz
    t.stamp = SimTime::from_ns(2500000LL * k);
    e.step(t, FaultTable());
    if (e.estimate().valid && first_valid < 0.0) first_valid = t.stamp.seconds();
    if (!e.estimate().valid) {
      EXPECT_EQ(e.estimate().confidence, 0.0) << "at " << t.stamp.seconds() << " s";
    }
  }
  // Valid from the first update at or after init_time (30 Hz updates, so within 1/30 s).
  EXPECT_GE(first_valid, 2.0);
  EXPECT_LT(first_valid, 2.0 + 1.0 / 30.0 + 1e-9);
  EXPECT_GT(e.estimate().confidence, 0.9);
}

TEST(Estimator, DivergenceAndFreeze) {
  EstimatorParams p;
  p.init_time = 0.0;
  p.drift_per_sqrt_m = 0.0;
  FaultTable div;
  div.add({FaultComponent::kEstimator, FaultType::kDegraded, -1, SimTime::from_whole_seconds(2),
           SimTime::max(), 0.5});
  const auto d = fly(p, 1, 10.0, div);
  const Eigen::Vector3d err = d.estimate().p_W - Eigen::Vector3d(50.0, 0.0, 10.0);
  EXPECT_NEAR(err.norm(), 0.5 * 8.0, 0.1);
  EXPECT_GT(d.estimate().innovation, 3.0);
  EXPECT_LT(d.estimate().confidence, 0.5);

  FaultTable frozen;
  frozen.add({FaultComponent::kEstimator, FaultType::kStuck, -1, SimTime::from_whole_seconds(2),
              SimTime::max(), 0.0});
  const auto f = fly(p, 1, 10.0, frozen);
  EXPECT_NEAR(f.estimate().p_W.x(), 10.0, 0.05);  // frozen at t = 2 s
  EXPECT_TRUE(f.estimate().valid);                // and it does not know it
}

/// The largest innovation seen after `from_s` on fly()'s line.
double max_innovation(const EstimatorParams& p, std::uint64_t seed, double seconds, double from_s,
                      const FaultTable& faults) {
  double worst = 0.0;
  fly(p, seed, seconds, faults, [&](const EstimatorModel& e, double t) {
    if (t >= from_s) worst = std::max(worst, e.estimate().innovation);
  });
  return worst;
}

TEST(Estimator, InnovationStaysInsideTheGateWhenPredictionAndMeasurementAgree) {
  // The statistic is a chi with two degrees of freedom: over 10 trials x 60 s x 30 Hz it never
  // reaches the gate of 5 (P = e^-12.5 per update), though the drift itself grows all along.
  const EstimatorParams p;
  for (std::uint64_t s = 0; s < 10; ++s) {
    const double worst = max_innovation(p, 40 + s, 60.0, 0.0, FaultTable());
    EXPECT_LT(worst, 5.0) << s;
    EXPECT_GT(worst, 1.0) << s;  // a statistic, not a constant
  }
}

TEST(Estimator, ADivergenceShowsInTheInnovationWithinASecond) {
  // 0.5 m/s of divergence from t = 2 s: the inertial prediction leaves the visual measurement.
  const EstimatorParams p;
  FaultTable div;
  div.add({FaultComponent::kEstimator, FaultType::kDegraded, -1, SimTime::from_whole_seconds(2),
           SimTime::max(), 0.5});
  EXPECT_LT(max_innovation(p, 3, 1.9, 0.0, div), 5.0);
  EXPECT_GT(max_innovation(p, 3, 3.0, 2.5, div), 5.0);
}

}  // namespace
}  // namespace msh::vehicle
