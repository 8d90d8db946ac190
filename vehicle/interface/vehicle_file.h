// VehicleFile: the top-level sections of a vehicle file (vehicle/lagr.yaml),
// the one place that knows them all. Every loader of a vehicle file opens it
// through VehicleFile().Load(), so a misspelt section (`pose_filtr:`) is an
// error naming file, line and key instead of silently giving defaults. Each
// section is decoded by its own module (listed in the section's doc).
#pragma once

#include "tools/common/settings.h"

namespace lagr {

const SettingsFile& VehicleFile();

}  // namespace lagr
