// `rangefinder list-cameras`: the cameras of this machine and the names to configure them by.
#pragma once

#include <vector>

#include "app/cli/commands.h"
#include "drivers/camera/camera_list.h"

namespace rangefinder::cli {

// Writes one block per camera (or, with json, one JSON object per line); "no cameras found"
// when there is none. Returns 0: finding no camera is an answer, not an error.
int writeCameraList(Streams io, bool json, const std::vector<drivers::CameraInfo>& cameras);

} // namespace rangefinder::cli
