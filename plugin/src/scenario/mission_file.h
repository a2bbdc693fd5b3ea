// Reads a scenario's `[mission]` table into MissionSettings (avalon/scenario/mission_settings.h).
#pragma once

#include "avalon/scenario/mission_settings.h"
#include "internal/config_reader.h"

namespace avalon::internal {

/// Throws ConfigError naming the file, line and field for a wrong type, an unknown field or a
/// value out of range.
MissionSettings ReadMissionSettings(const ConfigTable& t);

}  // namespace avalon::internal
