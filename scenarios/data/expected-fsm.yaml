# The transition oracle's specification: what the mission FSM is expected to do, written a
# second time, independently of autonomy/data/autonomy.yaml (the file the FSM runs). The oracle
# (scenarios/transition_oracle.*) reads only this file; a wrong row, a missing row or a priority
# inversion in the FSM's own configuration therefore shows up as incorrect transitions.
#
# Sources: the paper (../shared/seed/hybrid-autonomy-msh.tex; its rules, with line numbers, in
# ../shared/paper-semantics.yaml, which tests/scenarios/expected_fsm_test.cpp checks this file
# against) and, where the paper is silent, docs/autonomy.md's reasoning. Each rule says which.
#
# Form: rules, not a table. A rule maps events `on` in states `in` to state `to` (`to: reenter`
# restarts the same state). The first rule that matches (state, event) decides; no rule means
# the event is a self-transition: the state stays, with no exit and no entry (paper line 111).
states: [Idle, Init, PreChecks, Takeoff, Mission, Land, EmergencyLand, Terminate]
initial: Idle
final: [Terminate]

# Events queued in the same step are applied most urgent first (paper line 109 names
# priorities without an order; this order is docs/autonomy.md's reasoning: what threatens the
# airframe now, then what shortens the mission, then landing-site events, then tree outcomes).
priorities: [EmergencyBattery, BatteryCritical, StateEstimatorFailure, ActuatorFailure,
             AltimeterInconsistent, LinkLost, BatteryLow, LandingSiteSearchFailed,
             LandingSiteCheckFailed, NoLandingSitesFound, TakeoffAborted, Failure, Success]

rules:
  # Paper line 131/136: the nominal chain of tree successes.
  - {on: [Success], in: [Idle], to: Init}
  - {on: [Success], in: [Init], to: PreChecks}
  - {on: [Success], in: [PreChecks], to: Takeoff}
  - {on: [Success], in: [Takeoff], to: Mission}
  - {on: [Success], in: [Mission], to: Land}
  - {on: [Success], in: [Land, EmergencyLand], to: Terminate}
  # Paper line 136: a failing Takeoff or Land tree ends in EmergencyLand.
  - {on: [Failure], in: [Takeoff, Land], to: EmergencyLand}
  # docs/autonomy.md: a healthy vehicle whose mission tree failed lands at a site.
  - {on: [Failure], in: [Mission], to: Land}
  # Paper line 160: the final state is reached from EmergencyLand whatever its tree returns.
  - {on: [Failure], in: [EmergencyLand], to: Terminate}
  # On the ground (paper silent): any failure or health problem ends the flight before it starts.
  - {on: [Failure, EmergencyBattery, BatteryCritical, StateEstimatorFailure, ActuatorFailure],
     in: [Idle, Init, PreChecks], to: Terminate}
  - {on: [LinkLost], in: [Init, PreChecks], to: Terminate}
  - {on: [BatteryLow, AltimeterInconsistent], in: [PreChecks], to: Terminate}
  # Paper line 160 and 122: critical battery and estimator failure descend at once. EmergencyBattery,
  # ActuatorFailure and LinkLost (paper silent) are treated as just as severe (docs/autonomy.md).
  - {on: [EmergencyBattery, BatteryCritical, StateEstimatorFailure, ActuatorFailure, LinkLost],
     in: [Takeoff, Mission, Land], to: EmergencyLand}
  # Paper line 160: a low battery lands with the landing-site search.
  - {on: [BatteryLow], in: [Takeoff, Mission], to: Land}
  # docs/autonomy.md: an inconsistent altimeter lands with the final site check.
  - {on: [AltimeterInconsistent], in: [Takeoff, Mission], to: Land}
  # docs/autonomy.md: the Takeoff tree's own abort (back on the ground, disarmed) ends the flight.
  - {on: [TakeoffAborted], in: [Takeoff], to: Terminate}
  # Landing-site events (paper Table I names them, silent on transitions; docs/autonomy.md):
  # a site that failed its final check restarts Land on the next site; a search that failed
  # twice descends in place. NoLandingSitesFound stays a self-transition: Land searches again.
  - {on: [LandingSiteCheckFailed], in: [Land], to: reenter}
  - {on: [LandingSiteSearchFailed], in: [Land], to: EmergencyLand}
