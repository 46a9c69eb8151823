# Default parameters of the shipped autonomy (loaded by Coordinator::default_parameters for
# autonomy.yaml). Everything not listed keeps the default its module declares (Healthguard
# thresholds: autonomy/healthguard/healthguard.hpp). `msh verify` checks this file loads.
autonomy:
  bt_rate_hz: 20.0          # BT tick rate [Hz]
  lsd:
    enabled: true
  # Once the position estimate is not trusted (confidence < nodes.min_confidence), navigate on
  # the integrated velocity estimate for max_s (autonomy/navigation_frame.hpp, docs/autonomy.md).
  dead_reckoning:
    enabled: true
    max_s: 60.0            # [s]
    velocity_sigma: 0.05   # assumed velocity error, sigma growth [m/s]
  nodes:
    takeoff_altitude: 5.0         # used when the plan has no takeoff waypoint [m]
    climb_speed: 1.0              # [m/s]
    takeoff_timeout_factor: 2.0   # Timeout = factor * distance / speed + slack
    takeoff_timeout_slack_s: 5.0  # [s]
    mode_timeout_s: 3.0           # [s]
    min_soc: 0.3                  # HealthCheck (PreChecks asks 0.5 in its tree) [-]
    min_confidence: 0.5           # [-]
    descend_speed: 0.7            # takeoff abort descent (PX4 MPC_LAND_SPEED 0.7) [m/s]
    # Rapid descent, kept 20 % under the MSH gear's 1.5 m/s impact limit (vehicle preset) so a
    # late flare (a range finder reading high) still touches down intact [m/s].
    emergency_descent_speed: 1.2
    # Land's landing-site search flies this height above ground, held on the range finder:
    # LSD's recall with the scenarios' camera is 0.56 at 6 m, 0.26 at 8 m and 0 from 10 m on
    # (docs/lsd.md "Evaluation") [m]
    search_altitude: 6.0
    search_radius: 15.0           # [m]
    search_spacing: 5.0           # [m]
    search_speed: 2.0             # [m/s]
