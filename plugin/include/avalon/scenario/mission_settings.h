// The rescue mission's settings (a scenario's `[mission]` table, docs/mission.md): the crew to
// bring out, the DSRV's load per trip, the transit, the hatch procedure's steps and the mother
// submarine's speed while the DSRV mates with it. The mission itself is MissionRunner
// (avalon/scenario/mission.h); the mother submarine is the scenario's `[mother]`.
//
// SI units; speeds through the water [m/s], times [s], masses [kg].
#pragma once

#include <string>

namespace avalon {

struct MissionSettings {
  int crew = 72;      ///< people to bring out of the disabled submarine, [1, 1000]
  int capacity = 24;  ///< rescuees per trip (the real DSRV's 24, docs/references.md §3.1), >= 1
  /// Surge speed of the transit legs [m/s]: 1.5 m/s = 2.9 knots, within the 2–4 knots asked.
  double transit_speed = 1.5;
  double approach_speed = 0.5;  ///< surge speed once within `slow_distance` of the aim point [m/s]
  double slow_distance = 60.0;  ///< horizontal distance to the aim point to slow down [m]
  /// Horizontal distance to the aim point at which the landing guidance takes over [m].
  double approach_distance = 20.0;
  /// The aim point: this far astern of the target seat [m] and `aim_height` above it [m].
  double aim_astern = 20.0;
  double aim_height = 6.0;
  double heading_interval = 1.0;     ///< the transit's heading is re-aimed this often [s], > 0
  double drain_trunk_time = 10.0;    ///< hatch procedure: drain the hatch trunk [s]
  double open_hatches_time = 10.0;   ///< hatch procedure: open the hatches [s]
  double close_hatches_time = 10.0;  ///< before flooding the skirt: shut both hatches [s]
  /// The mother submarine's ordered speed while the DSRV releases from it and mates with it [m/s];
  /// it is ordered to stop (0) while the DSRV is away.
  double mother_speed = 0.3;
  /// Time from the start within which the DSRV must seal on the mother at the start [s].
  double start_seal_within = 120.0;
  std::string mother_seat = "aft";  ///< the seat the DSRV rides on, on the mother
  std::string rescue_seat = "aft";  ///< the disabled submarine's rescue seat
  double neutral_tolerance = 0.01;  ///< |W − B| / B after each transfer must stay within this
};

}  // namespace avalon
