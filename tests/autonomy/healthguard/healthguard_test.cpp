#include "autonomy/healthguard/healthguard.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace msh::autonomy {
namespace {

constexpr TimeNs kStep = 10'000'000;  // 100 Hz [ns]
constexpr TimeNs kSec = 1'000'000'000;

/// Nominal telemetry: every monitor comfortably healthy.
VehicleTelemetry nominal() {
  VehicleTelemetry tm;
  tm.estimate.valid = true;
  tm.estimate.position_sigma = 0.2;
  tm.estimate.confidence = 0.95;
  tm.estimate.innovation = 0.5;
  tm.estimate.p_W = Eigen::Vector3d(0, 0, 10);
  tm.battery = {24.0, 10.0, 0.9, true};
  tm.battery.consumed_ah = 0.0;  // nothing drawn: SoC and count agree
  tm.battery.full_charge_ah = 20.0;
  tm.actuators.rotor_count = 6;
  for (int i = 0; i < 6; ++i) {
    tm.actuators.commanded[static_cast<std::size_t>(i)] = 250.0;
    tm.actuators.measured[static_cast<std::size_t>(i)] = 250.0;
  }
  tm.link = {0.1, true};
  tm.range = {10.0, 10.0, true};
  tm.landed = LandedState::kInAir;
  return tm;
}

/// Deterministic pseudo-noise in [-1, 1] (a fixed LCG; no std distributions).
struct Noise {
  std::uint64_t s = 12345;
  double next() {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(s >> 11) / static_cast<double>(1ULL << 52) - 1.0;
  }
};

/// Runs `seconds` of 100 Hz steps with `shape(t_s, tm)` modifying the nominal telemetry.
std::vector<Event> run(Healthguard* hg, double seconds,
                       const std::function<void(double, VehicleTelemetry*)>& shape,
                       TimeNs start = 0) {
  std::vector<Event> out;
  const auto steps = static_cast<int>(std::llround(seconds * 100));
  for (int k = 0; k <= steps; ++k) {
    const TimeNs now = start + k * kStep;
    VehicleTelemetry tm = nominal();
    shape(static_cast<double>(k * kStep) / 1e9, &tm);
    tm.stamp = now;
    hg->step(now, tm, &out);
  }
  return out;
}

std::vector<Event> named(const std::vector<Event>& events, const std::string& name) {
  std::vector<Event> r;
  for (const auto& e : events) {
    if (e.name == name) r.push_back(e);
  }
  return r;
}

TEST(Healthguard, NominalTelemetryRaisesNothing) {
  Healthguard hg;
  hg.set_map_ground(0.0);  // nominal(): z 10 m, agl 10 m
  const auto ev = run(&hg, 10.0, [](double, VehicleTelemetry*) {});
  EXPECT_TRUE(ev.empty());
  for (const auto& s : hg.status()) {
    EXPECT_EQ(s.phase, MonitorPhase::kNominal) << s.key;
    // Without an energy model the energy margin has no input (the fixed SoC level stands in).
    EXPECT_EQ(s.input_valid, s.id != MonitorId::kBatteryEnergyMargin) << s.key;
  }
}

// A range finder reading 4 m long disagrees with the ground the landing-site map holds under the
// vehicle for as long as the fault lasts (the sliding-window residual sees only the step, and
// allows max_slope x the distance flown in its window).
TEST(Healthguard, RangeFinderOffsetAgainstTheMapGround) {
  Healthguard hg;
  hg.set_map_ground(0.0);
  const auto ev = run(&hg, 10.0, [](double t, VehicleTelemetry* tm) {
    if (t >= 4.0) tm->range.agl += 4.0;
  });
  const auto alarms = named(ev, events::kAltimeterInconsistent);
  ASSERT_FALSE(alarms.empty());
  bool from_map = false;
  for (const auto& e : alarms)
    from_map = from_map || e.detail.find("map_residual") != std::string::npos;
  EXPECT_TRUE(from_map);
  EXPECT_TRUE(hg.status(MonitorId::kAltimeterMapResidual).phase == MonitorPhase::kTripped);
  // Rocks and slopes inside a map cell (decimetres) are no fault; without a map ground the
  // monitor has no input.
  Healthguard rough;
  rough.set_map_ground(0.0);
  EXPECT_TRUE(named(run(&rough, 10.0,
                        [](double t, VehicleTelemetry* tm) { tm->range.agl += 0.5 * std::sin(t); }),
                    events::kAltimeterInconsistent)
                  .empty());
  Healthguard blind;
  run(&blind, 2.0, [](double, VehicleTelemetry*) {});
  EXPECT_FALSE(blind.status(MonitorId::kAltimeterMapResidual).input_valid);
}

// A sagging pack caps every rotor at the same top speed: the ones commanded above it are short
// but turn as fast as the fastest, which is not a failure; a rotor that stops is.
TEST(Healthguard, SpeedShortfallAtTheSharedCeilingIsNoFailure) {
  Healthguard hg;
  const auto ev = run(&hg, 5.0, [](double, VehicleTelemetry* tm) {
    for (std::size_t i = 0; i < 6; ++i) {
      tm->actuators.commanded[i] = 400.0;
      tm->actuators.measured[i] = i == 5 ? 297.0 : 300.0;  // 25 % short, all at the ceiling
    }
  });
  EXPECT_TRUE(named(ev, events::kActuatorFailure).empty());
  Healthguard stop;
  const auto failures =
      named(run(&stop, 5.0, [](double, VehicleTelemetry* tm) { tm->actuators.measured[4] = 0.0; }),
            events::kActuatorFailure);
  ASSERT_EQ(failures.size(), 1U);
  EXPECT_NE(failures[0].detail.find("monitor=actuator.speed_error"), std::string::npos);
}

// A rotor that lost thrust is commanded faster than the others for as long as the fault lasts;
// manoeuvres command them unevenly for a moment only.
TEST(Healthguard, RotorCommandAsymmetryIsAnActuatorFailure) {
  Healthguard hg;  // asymmetry: trip 0.07 over a 2 s low-pass, debounce 2 s, 3 s settle
  const auto ev = run(&hg, 20.0, [](double t, VehicleTelemetry* tm) {
    if (t >= 8.0) {
      tm->actuators.commanded[2] = tm->actuators.measured[2] = 250.0 * 1.12;  // ~20 % thrust loss
    }
  });
  const auto failures = named(ev, events::kActuatorFailure);
  ASSERT_EQ(failures.size(), 1U);
  EXPECT_NE(failures[0].detail.find("monitor=actuator.asymmetry"), std::string::npos);
  // The 2 s low-pass reaches 7 of the 12 % after ~1.75 s, then the 2 s debounce.
  const double t = static_cast<double>(failures[0].stamp) / 1e9;
  EXPECT_GT(t, 8.0 + 3.0);
  EXPECT_LT(t, 8.0 + 4.5);
}

TEST(Healthguard, RotorAsymmetryIgnoresManoeuvresLiftoffAndTheGround) {
  Healthguard hg;
  // A 0.5 s, 25 % differential every 4 s (turns, braking) in the air.
  auto ev = run(&hg, 30.0, [](double t, VehicleTelemetry* tm) {
    if (std::fmod(t, 4.0) < 0.5) tm->actuators.commanded[1] = tm->actuators.measured[1] = 312.5;
  });
  EXPECT_TRUE(named(ev, events::kActuatorFailure).empty());
  // On the ground the rotors may differ as they like (spool-up): not judged.
  Healthguard ground;
  ev = run(&ground, 10.0, [](double, VehicleTelemetry* tm) {
    tm->landed = LandedState::kOnGround;
    tm->actuators.commanded[0] = tm->actuators.measured[0] = 400.0;
  });
  EXPECT_TRUE(ev.empty());
  EXPECT_FALSE(ground.status(MonitorId::kActuatorAsymmetry).input_valid);
  // Just after liftoff (within the 3 s settle) neither.
  Healthguard liftoff;
  ev = run(&liftoff, 2.5, [](double, VehicleTelemetry* tm) {
    tm->actuators.commanded[0] = tm->actuators.measured[0] = 400.0;
  });
  EXPECT_TRUE(named(ev, events::kActuatorFailure).empty());
}

TEST(Healthguard, SocStepFiresOnceAfterDebounceWithMeasurement) {
  Healthguard hg;  // soc_low: trip 0.30, debounce 1.0 s
  const auto ev = run(&hg, 5.0, [](double t, VehicleTelemetry* tm) {
    tm->battery.state_of_charge = t >= 1.0 ? 0.28 : 0.5;
  });
  const auto low = named(ev, events::kBatteryLow);
  ASSERT_EQ(low.size(), 1U);
  EXPECT_EQ(low[0].stamp, 2 * kSec);  // condition from t = 1 s, debounce 1 s
  EXPECT_DOUBLE_EQ(low[0].measurement, 0.28);
  EXPECT_EQ(low[0].source, EventSource::kHealthguard);
  EXPECT_NE(low[0].detail.find("monitor=battery.soc_low"), std::string::npos) << low[0].detail;
  EXPECT_NE(low[0].detail.find("latency_ns=1000000000"), std::string::npos) << low[0].detail;
  EXPECT_TRUE(named(ev, events::kBatteryCritical).empty());
  ASSERT_EQ(hg.detections().size(), 1U);
  EXPECT_EQ(hg.detections()[0].condition_since, kSec);
  EXPECT_EQ(hg.detections()[0].emitted, 2 * kSec);
  EXPECT_EQ(hg.status(MonitorId::kBatterySocLow).phase, MonitorPhase::kTripped);
}

// An MSH-class energy model: 3471 W, 41 V, floor 15 %, a 150 s landing, 10 % reserve.
HealthguardConfig with_energy_model() {
  HealthguardConfig c = HealthguardConfig::defaults();
  c.energy.hover_power_w = 3471.0;
  c.energy.pack_voltage_v = 41.0;
  c.energy.reserve = 0.1;
  c.energy.landing_time_s = 150.0;
  return c;
}

TEST(Healthguard, EnergyMarginRaisesBatteryLowWhileALandingStillFits) {
  // 20 Ah at 41 V: a landing prices 150 s x 3471 W x 1.1 = 159.1 Wh, i.e. SoC 0.15 + 0.194.
  // The SoC falls 1 point per second from 0.45: the margin crosses 0 at SoC 0.344 (t = 10.6 s)
  // and BatteryLow follows the 2 s debounce, with the fixed 30 % level out of the game.
  Healthguard hg(with_energy_model());
  const auto ev = run(&hg, 20.0, [](double t, VehicleTelemetry* tm) {
    tm->battery.state_of_charge = 0.45 - 0.01 * t;
    tm->battery.consumed_ah = 20.0 * (0.9 - tm->battery.state_of_charge);
    tm->battery.voltage = 41.0;
    tm->battery.current = 3471.0 / 41.0;
  });
  const auto low = named(ev, events::kBatteryLow);
  ASSERT_EQ(low.size(), 1U);
  EXPECT_NE(low[0].detail.find("monitor=battery.energy_margin"), std::string::npos)
      << low[0].detail;
  const double t_low = static_cast<double>(low[0].stamp) / 1e9;
  EXPECT_NEAR(t_low, 10.6 + 2.0, 0.05);
  EXPECT_EQ(hg.status(MonitorId::kBatterySocLow).phase, MonitorPhase::kNominal);
  EXPECT_FALSE(hg.status(MonitorId::kBatterySocLow).input_valid);
}

TEST(Healthguard, EnergyMarginUsesTheMeasuredPowerWhenItIsHigher) {
  // At SoC 0.40 the model's landing fits (usable 205 Wh > 159 Wh); a measured 5 kW does not
  // (229 Wh; the low-pass starts at the first airborne sample): BatteryLow after the debounce.
  Healthguard hg(with_energy_model());
  const auto ev = run(&hg, 120.0, [](double, VehicleTelemetry* tm) {
    tm->battery.state_of_charge = 0.40;
    tm->battery.consumed_ah = 10.0;
    tm->battery.voltage = 41.0;
    tm->battery.current = 5000.0 / 41.0;
  });
  EXPECT_EQ(named(ev, events::kBatteryLow).size(), 1U);
  EXPECT_NEAR(hg.measured_power_w(), 5000.0, 1.0);
  Healthguard hover(with_energy_model());
  EXPECT_TRUE(named(run(&hover, 120.0,
                        [](double, VehicleTelemetry* tm) {
                          tm->battery.state_of_charge = 0.40;
                          tm->battery.consumed_ah = 10.0;
                          tm->battery.voltage = 41.0;
                          tm->battery.current = 3471.0 / 41.0;
                        }),
                    events::kBatteryLow)
                  .empty());
}

TEST(Healthguard, EnergyMarginIsNotJudgedOnTheGround) {
  Healthguard hg(with_energy_model());
  const auto ev = run(&hg, 10.0, [](double, VehicleTelemetry* tm) {
    tm->battery.state_of_charge = 0.2;  // far too little for a landing, but landed
    tm->landed = LandedState::kOnGround;
  });
  EXPECT_TRUE(named(ev, events::kBatteryLow).empty());
  EXPECT_FALSE(hg.status(MonitorId::kBatteryEnergyMargin).input_valid);
}

TEST(Healthguard, SocRampCrossesLowCriticalEmergencyInOrder) {
  Healthguard hg;
  // 0.5 -> 0.0 over 50 s (1 %/s), the charge drawn counted alike (no deficit).
  const auto ev = run(&hg, 60.0, [](double t, VehicleTelemetry* tm) {
    tm->battery.state_of_charge = std::max(0.0, 0.5 - 0.01 * t);
    tm->battery.consumed_ah = 20.0 * (0.5 - tm->battery.state_of_charge);
  });
  ASSERT_EQ(ev.size(), 3U);
  EXPECT_EQ(ev[0].name, events::kBatteryLow);
  EXPECT_EQ(ev[1].name, events::kBatteryCritical);
  EXPECT_EQ(ev[2].name, events::kEmergencyBattery);
  // Each fires debounce after the ramp crossed its trip; the measurement is below the trip.
  EXPECT_NEAR(static_cast<double>(ev[0].stamp) / 1e9, 20.0 + 1.0, 0.02);
  EXPECT_NEAR(static_cast<double>(ev[1].stamp) / 1e9, 35.0 + 1.0, 0.02);
  EXPECT_NEAR(static_cast<double>(ev[2].stamp) / 1e9, 43.0 + 0.5, 0.02);
  EXPECT_LT(ev[0].measurement, 0.30);
  EXPECT_LT(ev[1].measurement, 0.15);
  EXPECT_LT(ev[2].measurement, 0.07);
}

TEST(Healthguard, NoiseAroundTripDoesNotChatter) {
  Healthguard hg;
  Noise noise;
  // SoC dithering +-0.02 around the 0.30 trip for 60 s: inside the hysteresis band (clear 0.35)
  // it may fire once, never twice.
  const auto ev = run(&hg, 60.0, [&](double, VehicleTelemetry* tm) {
    tm->battery.state_of_charge = 0.30 + 0.02 * noise.next();
  });
  EXPECT_LE(named(ev, events::kBatteryLow).size(), 1U);
  // Noise on the innovation around its 5.0 trip, with a debounce of 0.5 s: white noise at 100 Hz
  // never stays above trip for 50 consecutive samples, so nothing fires.
  Healthguard hg2;
  const auto ev2 = run(&hg2, 60.0, [&](double, VehicleTelemetry* tm) {
    tm->estimate.innovation = 4.8 + 0.5 * noise.next();
  });
  EXPECT_TRUE(ev2.empty());
  EXPECT_GT(hg2.status(MonitorId::kEstimatorInnovation).transients_rejected, 10U);
}

TEST(Healthguard, SpikeShorterThanDebounceIsRejected) {
  Healthguard hg;  // estimator.sigma: trip 2 m, debounce 0.5 s
  const auto ev = run(&hg, 5.0, [](double t, VehicleTelemetry* tm) {
    if (t >= 1.0 && t < 1.4) tm->estimate.position_sigma = 10.0;  // 0.4 s spike
  });
  EXPECT_TRUE(ev.empty());
  EXPECT_EQ(hg.status(MonitorId::kEstimatorSigma).transients_rejected, 1U);
  EXPECT_EQ(hg.status(MonitorId::kEstimatorSigma).phase, MonitorPhase::kNominal);
}

TEST(Healthguard, RecoveryThenSecondCrossingGivesSecondEvent) {
  Healthguard hg;  // estimator.confidence: trip 0.3, clear 0.5, debounce 0.5, recover 2.0
  const auto ev = run(&hg, 20.0, [](double t, VehicleTelemetry* tm) {
    if (t >= 1.0 && t < 4.0) tm->estimate.confidence = 0.1;   // crossing 1
    if (t >= 4.0 && t < 5.0) tm->estimate.confidence = 0.6;   // 1 s recovery: too short
    if (t >= 5.0 && t < 6.0) tm->estimate.confidence = 0.1;   // still the same episode
    if (t >= 6.0 && t < 10.0) tm->estimate.confidence = 0.6;  // real recovery (>= 2 s)
    if (t >= 12.0) tm->estimate.confidence = 0.2;             // crossing 2
  });
  const auto f = named(ev, events::kStateEstimatorFailure);
  ASSERT_EQ(f.size(), 2U);
  EXPECT_EQ(f[0].stamp, kSec + kSec / 2);
  EXPECT_DOUBLE_EQ(f[0].measurement, 0.1);
  EXPECT_EQ(f[1].stamp, 12 * kSec + kSec / 2);
  EXPECT_DOUBLE_EQ(f[1].measurement, 0.2);
  EXPECT_EQ(hg.status(MonitorId::kEstimatorConfidence).events, 2U);
}

TEST(Healthguard, InvalidEstimateCountsAsLostConfidence) {
  Healthguard hg;
  const auto ev = run(&hg, 2.0, [](double t, VehicleTelemetry* tm) {
    if (t >= 0.5) tm->estimate.valid = false;
  });
  const auto f = named(ev, events::kStateEstimatorFailure);
  ASSERT_EQ(f.size(), 1U);
  EXPECT_DOUBLE_EQ(f[0].measurement, 0.0);
  EXPECT_NE(f[0].detail.find("estimator.confidence"), std::string::npos);
}

// At start-up over a real link the first heartbeat and the first estimate take a moment: no
// LinkLost or StateEstimatorFailure before they were ever up; losing them afterwards still is.
TEST(Healthguard, NothingToLoseBeforeTheLinkAndEstimateWereEverUp) {
  Healthguard hg;
  const auto ev = run(&hg, 6.0, [](double t, VehicleTelemetry* tm) {
    if (t < 2.0) {  // nothing received yet
      tm->estimate.valid = false;
      tm->link.connected = false;
    }
    if (t >= 4.0) tm->estimate.valid = false;  // a real loss
  });
  const auto f = named(ev, events::kStateEstimatorFailure);
  ASSERT_EQ(f.size(), 1U);
  EXPECT_GE(static_cast<double>(f[0].stamp) / 1e9, 4.0);
  EXPECT_TRUE(named(ev, events::kLinkLost).empty());
}

TEST(Healthguard, VoltageSagAndOvercurrent) {
  Healthguard hg;  // voltage trip 19.8 V, current trip 40 A, both debounce 2 s
  const auto ev = run(&hg, 10.0, [](double t, VehicleTelemetry* tm) {
    if (t >= 1.0 && t < 2.5) tm->battery.voltage = 19.0;  // 1.5 s sag: rejected
    if (t >= 5.0) tm->battery.voltage = 19.5;             // sustained
    if (t >= 3.0 && t < 3.5) tm->battery.current = 80.0;  // short burst: rejected
  });
  const auto c = named(ev, events::kBatteryCritical);
  ASSERT_EQ(c.size(), 1U);
  EXPECT_EQ(c[0].stamp, 7 * kSec);
  EXPECT_DOUBLE_EQ(c[0].measurement, 19.5);
  EXPECT_NE(c[0].detail.find("battery.voltage"), std::string::npos);
  EXPECT_EQ(hg.status(MonitorId::kBatteryCurrent).transients_rejected, 1U);

  Healthguard hg2;
  const auto ev2 = run(&hg2, 5.0, [](double t, VehicleTelemetry* tm) {
    if (t >= 1.0) tm->battery.current = 45.0;
  });
  ASSERT_EQ(named(ev2, events::kBatteryCritical).size(), 1U);
  EXPECT_DOUBLE_EQ(ev2[0].measurement, 45.0);
}

/// A 20 Ah pack drawing 40 A (1/30 of its charge a minute) whose gauge SoC falls `rate` times
/// as fast as the charge counted says, from SoC 0.9.
void drain(double t, double rate, VehicleTelemetry* tm) {
  tm->battery.consumed_ah = 40.0 * t / 3600.0;
  tm->battery.full_charge_ah = 20.0;
  tm->battery.state_of_charge = 0.9 - rate * tm->battery.consumed_ah / 20.0;
}

// The SoC deficit: the reported SoC against coulomb counting from the first sample. A gauge
// error of a few points (here a 4-point step, as the voltage correction moves a healthy gauge)
// is no fault; a pack whose SoC falls 1.5 times as fast as its charge drawn (a third of its
// capacity lost) is BatteryLow once the deficit passes 7 points for 5 s, long before SoC 30 %.
TEST(Healthguard, SocFallingFasterThanTheChargeDrawnIsALostCapacity) {
  Healthguard healthy;
  const auto ok = run(&healthy, 300.0, [](double t, VehicleTelemetry* tm) {
    drain(t, 1.0, tm);
    if (t > 100.0) tm->battery.state_of_charge -= 0.04;
  });
  EXPECT_TRUE(named(ok, events::kBatteryLow).empty());
  EXPECT_TRUE(healthy.status(MonitorId::kBatterySocDeficit).input_valid);
  EXPECT_NEAR(healthy.status(MonitorId::kBatterySocDeficit).value, 0.04, 1e-9);

  Healthguard faded;
  const auto ev = run(&faded, 300.0, [](double t, VehicleTelemetry* tm) { drain(t, 1.5, tm); });
  const auto low = named(ev, events::kBatteryLow);
  ASSERT_EQ(low.size(), 1U);
  EXPECT_NE(low[0].detail.find("battery.soc_deficit"), std::string::npos);
  // deficit = 0.5 x counted fraction = 0.5 x t / 1800 passes 0.07 at t = 252 s, + 5 s.
  EXPECT_NEAR(static_cast<double>(low[0].stamp) / kSec, 252.0 + 5.0, 0.02);
  EXPECT_GT(faded.status(MonitorId::kBatterySocLow).value, 0.30);  // SoC itself still fine
}

// Without a consumed count, or without any capacity (none in the telemetry, no
// battery.capacity_ah), the monitor has no input; the parameter stands in for the telemetry.
TEST(Healthguard, SocDeficitNeedsACountAndACapacity) {
  Healthguard no_count;
  run(&no_count, 2.0, [](double, VehicleTelemetry* tm) {
    tm->battery.consumed_ah = std::numeric_limits<double>::quiet_NaN();
  });
  EXPECT_FALSE(no_count.status(MonitorId::kBatterySocDeficit).input_valid);
  Healthguard no_capacity;
  run(&no_capacity, 2.0, [](double t, VehicleTelemetry* tm) {
    drain(t, 2.0, tm);
    tm->battery.full_charge_ah = std::numeric_limits<double>::quiet_NaN();
  });
  EXPECT_FALSE(no_capacity.status(MonitorId::kBatterySocDeficit).input_valid);
  HealthguardConfig cfg = HealthguardConfig::defaults();
  cfg.battery_capacity_ah = 20.0;
  Healthguard from_param(cfg);
  const auto ev = run(&from_param, 300.0, [](double t, VehicleTelemetry* tm) {
    drain(t, 1.5, tm);
    tm->battery.full_charge_ah = std::numeric_limits<double>::quiet_NaN();
  });
  EXPECT_EQ(named(ev, events::kBatteryLow).size(), 1U);
}

TEST(Healthguard, InvalidBatteryHoldsState) {
  Healthguard hg;
  const auto ev = run(&hg, 6.0, [](double t, VehicleTelemetry* tm) {
    tm->battery.state_of_charge = 0.0;
    tm->battery.valid = t > 4.0;  // invalid readings are ignored, then 0 %
  });
  ASSERT_EQ(named(ev, events::kBatteryLow).size(), 1U);
  EXPECT_EQ(named(ev, events::kBatteryLow)[0].stamp, 5 * kSec + kStep);  // 4.01 s + 1 s
}

TEST(Healthguard, ActuatorRotorSlowdown) {
  Healthguard hg;  // speed_error trip 0.2, debounce 0.3 s
  const auto ev = run(&hg, 3.0, [](double t, VehicleTelemetry* tm) {
    // Rotor 3 ramps down from 250 to 150 rad/s between t = 1 and 2 s (40 % error at the end).
    if (t >= 1.0) tm->actuators.measured[3] = 250.0 - 100.0 * std::min(1.0, t - 1.0);
    tm->actuators.measured[1] = 255.0;  // 2 % on another rotor: harmless
  });
  const auto a = named(ev, events::kActuatorFailure);
  ASSERT_EQ(a.size(), 1U);
  // The error 0.4 (t - 1) passes 0.2 at t = 1.5 s; low-passed over 0.5 s, 0.4 (s - 0.5 (1 -
  // e^(-2 s))) passes it at s = 0.92 s, t = 1.92 s; + 0.3 s debounce.
  EXPECT_NEAR(static_cast<double>(a[0].stamp) / 1e9, 2.22, 0.02);
  EXPECT_GT(a[0].measurement, 0.2);
  EXPECT_LT(a[0].measurement, 0.35);
}

// A healthy motor with a 0.1 s lag following a step in its command: the raw speed error is
// above 20 % for longer than the debounce, the error against the lagged command is not.
TEST(Healthguard, ActuatorLagOfAHealthyMotorIsNotAFailure) {
  const auto healthy_motor = [](double t, VehicleTelemetry* tm) {
    for (int r = 0; r < tm->actuators.rotor_count; ++r) {
      const auto i = static_cast<std::size_t>(r);
      const double cmd = t < 1.0 ? 250.0 : 400.0;
      tm->actuators.commanded[i] = cmd;
      tm->actuators.measured[i] = t < 1.0 ? 250.0 : 400.0 - 150.0 * std::exp(-(t - 1.0) / 0.1);
    }
  };
  HealthguardConfig lagged = HealthguardConfig::defaults();
  lagged.actuator_time_constant = 0.1;
  Healthguard with_lag(lagged);
  EXPECT_TRUE(named(run(&with_lag, 3.0, healthy_motor), events::kActuatorFailure).empty());
  // Without the motor model a slow healthy motor trips: with a 0.8 s lag the raw error stays
  // above 20 % for 0.8 ln(150 / 80) = 0.50 s, longer than the 0.3 s debounce.
  // (Rotor 0 is the slow one: a shortfall all rotors share is a ceiling, not a failure.)
  const auto slow_motor = [](double t, VehicleTelemetry* tm) {
    for (int r = 0; r < tm->actuators.rotor_count; ++r) {
      const auto i = static_cast<std::size_t>(r);
      const double tau = r == 0 ? 0.8 : 0.1;
      tm->actuators.commanded[i] = t < 1.0 ? 250.0 : 400.0;
      tm->actuators.measured[i] = t < 1.0 ? 250.0 : 400.0 - 150.0 * std::exp(-(t - 1.0) / tau);
    }
  };
  HealthguardConfig unfiltered = HealthguardConfig::defaults();
  unfiltered.actuator_error_time_constant = 0.0;
  Healthguard raw(unfiltered);
  EXPECT_EQ(named(run(&raw, 3.0, slow_motor), events::kActuatorFailure).size(), 1U);
  HealthguardConfig slow = HealthguardConfig::defaults();
  slow.actuator_time_constant = 0.8;
  Healthguard modelled(slow);
  EXPECT_TRUE(named(run(&modelled, 3.0, slow_motor), events::kActuatorFailure).empty());
  // A rotor that really stalls is still caught with the motor model on.
  Healthguard stalled(lagged);
  const auto ev = run(&stalled, 3.0, [&](double t, VehicleTelemetry* tm) {
    healthy_motor(t, tm);
    if (t >= 2.0) tm->actuators.measured[2] = 100.0;
  });
  EXPECT_EQ(named(ev, events::kActuatorFailure).size(), 1U);
}

// The attitude loop swings a rotor's command between 0 and full speed faster than the telemetry
// samples it (as it does fighting the ground before touchdown): a 52.5 ms square wave seen every
// 50 ms reads as a slow beat, the samples high for a second while the healthy motor turns at
// the mean. The lag filter fed with those samples is not what the motor followed, so the rotor
// reads short for many samples in a row. Averaged over 0.5 s the difference is gone;
// unfiltered it was an ActuatorFailure (5 false alarms in the shipped campaigns, at touchdown).
TEST(Healthguard, ACommandChangingBetweenSamplesIsNoFailure) {
  const auto fly = [](Healthguard* hg) {
    std::vector<Event> out;
    double cmd = 250.0;
    double speed = 250.0;
    const double alpha = 1.0 - std::exp(-0.0025 / 0.1);  // the motor, 0.1 s, at 400 Hz
    for (int k = 0; k < 400 * 4; ++k) {
      cmd = (k % 21) < 10 ? 320.0 : 0.0;  // 52.5 ms period
      speed += alpha * (cmd - speed);
      if (k % 20 != 0) continue;  // telemetry at 20 Hz
      VehicleTelemetry tm = nominal();
      tm.actuators.commanded[0] = cmd;
      tm.actuators.measured[0] = speed;
      const TimeNs now = static_cast<TimeNs>(k) * 2'500'000;
      tm.stamp = now;
      hg->step(now, tm, &out);
    }
    return named(out, events::kActuatorFailure);
  };
  HealthguardConfig cfg = HealthguardConfig::defaults();
  cfg.actuator_time_constant = 0.1;
  Healthguard averaged(cfg);
  EXPECT_TRUE(fly(&averaged).empty());
  cfg.actuator_error_time_constant = 0.0;
  Healthguard sample_by_sample(cfg);
  EXPECT_FALSE(fly(&sample_by_sample).empty());
}

TEST(Healthguard, ActuatorIdleRotorsOnTheGroundAreFine) {
  Healthguard hg;
  const auto ev = run(&hg, 2.0, [](double, VehicleTelemetry* tm) {
    for (auto& c : tm->actuators.commanded)
      c = 0.0;
    for (auto& m : tm->actuators.measured)
      m = 3.0;  // noise below min_command
  });
  EXPECT_TRUE(ev.empty());
}

// Within actuator.min_agl (1 m) of the ground the gear's contact saturates the attitude loop
// before the land detector says "landed": a rotor reading short there is not judged. The same
// rotor at 1.5 m is a failure.
TEST(Healthguard, RotorsAreNotJudgedOnTheGear) {
  const auto short_rotor = [](double agl) {
    return [agl](double, VehicleTelemetry* tm) {
      tm->range.agl = agl;
      tm->actuators.measured[2] = 100.0;  // commanded 250
    };
  };
  Healthguard on_gear;
  EXPECT_TRUE(named(run(&on_gear, 3.0, short_rotor(0.4)), events::kActuatorFailure).empty());
  Healthguard airborne;
  EXPECT_EQ(named(run(&airborne, 3.0, short_rotor(1.5)), events::kActuatorFailure).size(), 1U);
}

TEST(Healthguard, LinkLostOnHeartbeatAgeAndDisconnect) {
  Healthguard hg;  // trip 3 s, no debounce
  const auto ev = run(&hg, 10.0, [](double t, VehicleTelemetry* tm) {
    if (t >= 1.0 && t < 5.0) tm->link.heartbeat_age = t - 1.0;  // ramps to 4 s
    if (t >= 7.0) tm->link.connected = false;
  });
  const auto l = named(ev, events::kLinkLost);
  ASSERT_EQ(l.size(), 2U);
  EXPECT_NEAR(static_cast<double>(l[0].stamp) / 1e9, 4.01, 0.011);
  EXPECT_GT(l[0].measurement, 3.0);
  EXPECT_EQ(l[1].stamp, 7 * kSec);  // recovered at 5 s (1 s recovery), then disconnect
  EXPECT_TRUE(std::isinf(l[1].measurement));
}

TEST(Healthguard, AltimeterFollowsTerrainButCatchesRangeFinderFault) {
  Healthguard hg;  // residual trip 2 m over 2 s, max slope 1.0
  // Flying east at 5 m/s at z = 20 over terrain rising with slope 0.3 (well within 1.0): the
  // LRF AGL shrinks as the ground rises; d = z - agl grows, but slower than slope x distance.
  const auto terrain = [](double x) { return 0.3 * x; };
  const auto ev = run(&hg, 20.0, [&](double t, VehicleTelemetry* tm) {
    const double x = 5.0 * t;
    tm->estimate.p_W = Eigen::Vector3d(x, 0, 20.0 + 0.5 * terrain(x));
    tm->range.agl = tm->estimate.p_W.z() - terrain(x);
  });
  EXPECT_TRUE(named(ev, events::kAltimeterInconsistent).empty());

  // Hovering, then the LRF jumps by +6 m (a stuck/ghost return) at t = 5 s.
  Healthguard hg2;
  const auto ev2 = run(&hg2, 10.0, [](double t, VehicleTelemetry* tm) {
    tm->estimate.p_W = Eigen::Vector3d(0, 0, 15.0);
    tm->range.agl = t >= 5.0 ? 21.0 : 15.0;
  });
  const auto a = named(ev2, events::kAltimeterInconsistent);
  ASSERT_EQ(a.size(), 1U);
  EXPECT_NEAR(static_cast<double>(a[0].stamp) / 1e9, 5.5, 0.02);
  EXPECT_NEAR(a[0].measurement, 6.0, 1e-9);
}

TEST(Healthguard, AltimeterCatchesVerticalEstimateDriftWhileHovering) {
  Healthguard hg;
  // The estimate drifts up at 2 m/s while the true height (LRF) stays 10 m: in a 2 s window the
  // residual reaches ~4 m > 2 m.
  const auto ev = run(&hg, 6.0, [](double t, VehicleTelemetry* tm) {
    tm->estimate.p_W = Eigen::Vector3d(0, 0, 10.0 + (t >= 2.0 ? 2.0 * (t - 2.0) : 0.0));
    tm->range.agl = 10.0;
  });
  const auto a = named(ev, events::kAltimeterInconsistent);
  ASSERT_EQ(a.size(), 1U);
  // Residual > 2 m about 1 s after the drift starts, + 0.5 s debounce.
  EXPECT_NEAR(static_cast<double>(a[0].stamp) / 1e9, 3.5, 0.15);
}

TEST(Healthguard, ConfigFromParametersAndDisabledMonitor) {
  ParameterServer p;
  HealthguardConfig::declare_parameters(&p);
  p.load_yaml_string(
      "healthguard:\n  battery:\n    soc_low: {trip: 0.5, clear: 0.6, debounce_s: 0.0}\n"
      "  link.heartbeat_age.enabled: false\n",
      "hg.yaml");
  Healthguard hg(HealthguardConfig::from_params(p));
  const auto ev = run(&hg, 1.0, [](double, VehicleTelemetry* tm) {
    tm->battery.state_of_charge = 0.45;
    tm->link.connected = false;
  });
  ASSERT_EQ(ev.size(), 1U);
  EXPECT_EQ(ev[0].name, events::kBatteryLow);
  EXPECT_EQ(ev[0].stamp, 0);  // no debounce: the first sample
  EXPECT_EQ(hg.status(MonitorId::kLinkHeartbeatAge).phase, MonitorPhase::kDisabled);
}

TEST(Healthguard, ResetClearsEverything) {
  Healthguard hg;
  (void)run(&hg, 3.0, [](double, VehicleTelemetry* tm) { tm->battery.state_of_charge = 0.1; });
  EXPECT_FALSE(hg.detections().empty());
  hg.reset();
  EXPECT_TRUE(hg.detections().empty());
  for (const auto& s : hg.status())
    EXPECT_EQ(s.events, 0U);
}

TEST(Healthguard, RejectsClearOnWrongSide) {
  HealthguardConfig c = HealthguardConfig::defaults();
  c.monitors[static_cast<std::size_t>(MonitorId::kBatterySocLow)].clear = 0.1;  // below 0.30
  EXPECT_THROW(Healthguard{c}, std::invalid_argument);
}

// ---- ground clearance ----------------------------------------------------------------------

/// The events of the ground-clearance monitor among `events`.
std::vector<Event> ground_events(const std::vector<Event>& events) {
  std::vector<Event> r;
  for (const auto& e : events)
    if (e.detail.find("monitor=ground.clearance") != std::string::npos) r.push_back(e);
  return r;
}

/// Level flight east at 5 m/s at z = 20 m over ground rising 1 m/s from 10 m below (a 20 %
/// grade): the range finder's AGL falls from 10 m to 0 in 10 s.
void into_rising_ground(double t, VehicleTelemetry* tm) {
  tm->estimate.p_W = Eigen::Vector3d(5.0 * t, 0.0, 20.0);
  tm->estimate.v_W = Eigen::Vector3d(5.0, 0.0, 0.0);
  tm->range.agl = std::max(0.0, 10.0 - t);
  tm->range.distance = tm->range.agl;
}

TEST(HealthguardGround, FlightIntoRisingGroundRaisesAltimeterInconsistentBeforeContact) {
  Healthguard hg;
  const auto ev = ground_events(run(&hg, 9.0, into_rising_ground));
  ASSERT_EQ(ev.size(), 1U);
  EXPECT_EQ(ev[0].name, events::kAltimeterInconsistent);
  const MonitorConfig& m =
      hg.config().monitors[static_cast<std::size_t>(MonitorId::kGroundClearance)];
  // Below the trip for the debounce: at 10 - 4 + 0.3 = 6.3 s, 3.7 m above the ground.
  EXPECT_NEAR(static_cast<double>(ev[0].stamp) / 1e9, 10.0 - m.trip + m.debounce_s, 0.011);
  EXPECT_NEAR(ev[0].measurement, m.trip - m.debounce_s, 0.011);
  EXPECT_GT(ev[0].measurement, 3.0);
}

TEST(HealthguardGround, LandingDescentsAreNotJudged) {
  // Offboard descent at the Land tree's 0.7 m/s from 10 m to the ground, then on the ground.
  Healthguard hg;
  auto descent = [](double t, VehicleTelemetry* tm) {
    const double agl = std::max(0.0, 10.0 - 0.7 * t);
    tm->estimate.p_W = Eigen::Vector3d(0.0, 0.0, agl);
    tm->estimate.v_W = Eigen::Vector3d(0.0, 0.0, agl > 0.0 ? -0.7 : 0.0);
    tm->range.agl = agl;
    tm->landed = agl > 0.0 ? LandedState::kInAir : LandedState::kOnGround;
  };
  EXPECT_TRUE(ground_events(run(&hg, 20.0, descent)).empty());
  // PX4's AUTO.LAND, descending or hovering low before it does: not judged either.
  Healthguard hg2;
  (void)run(&hg2, 1.0, [](double, VehicleTelemetry*) {});  // armed at 10 m
  auto autoland = [](double, VehicleTelemetry* tm) {
    tm->mode = FlightMode::kAutoLand;
    tm->range.agl = 1.0;
  };
  EXPECT_TRUE(ground_events(run(&hg2, 3.0, autoland, 2 * kSec)).empty());
  EXPECT_FALSE(hg2.status(MonitorId::kGroundClearance).input_valid);
}

TEST(HealthguardGround, TakeoffIsJudgedOnlyOnceAboveTheArmingHeight) {
  Healthguard hg;
  // A hover at 2 m right after liftoff (below arm_agl): not judged.
  auto low_hover = [](double, VehicleTelemetry* tm) {
    tm->estimate.p_W.z() = 2.0;
    tm->range.agl = 2.0;
  };
  EXPECT_TRUE(ground_events(run(&hg, 3.0, low_hover)).empty());
  EXPECT_FALSE(hg.status(MonitorId::kGroundClearance).input_valid);
  // Once it has climbed above arm_agl, a level flight at 2 m (the ground having come up) is.
  (void)run(
      &hg, 1.0, [](double, VehicleTelemetry*) {}, 4 * kSec);
  const auto ev = ground_events(run(&hg, 2.0, low_hover, 6 * kSec));
  ASSERT_EQ(ev.size(), 1U);
  // Back on the ground, the next flight's first metres are not judged again.
  (void)run(
      &hg, 1.0, [](double, VehicleTelemetry* tm) { tm->landed = LandedState::kOnGround; },
      9 * kSec);
  EXPECT_TRUE(ground_events(run(&hg, 3.0, low_hover, 11 * kSec)).empty());
}

TEST(HealthguardGround, ParametersMoveTheGuard) {
  ParameterServer p;
  HealthguardConfig::declare_parameters(&p);
  p.load_yaml_string(
      "healthguard.ground.clearance.trip: 6\nhealthguard.ground.clearance.clear: 8\n"
      "healthguard.ground.arm_agl: 8\n",
      "hg.yaml");
  const HealthguardConfig c = HealthguardConfig::from_params(p);
  EXPECT_DOUBLE_EQ(c.ground_arm_agl, 8.0);
  Healthguard hg(c);
  const auto ev = ground_events(run(&hg, 9.0, into_rising_ground));
  ASSERT_EQ(ev.size(), 1U);
  EXPECT_NEAR(ev[0].measurement, 6.0 - 0.3, 0.011);
}

}  // namespace
}  // namespace msh::autonomy
