// SPDX-License-Identifier: Apache-2.0
// `rangefinder list-cameras`: the cameras of this machine and the names to configure them by.
#pragma once

#include <vector>

#include "app/cli/commands.h"
#include "drivers/camera/camera_list.h"
#include "drivers/camera/libcamera_camera.h"

namespace rangefinder::cli {

// Writes one block per V4L2 camera, then a line per libcamera camera (or, with json, one JSON
// object per line); "no cameras found" when there is none. Returns 0: finding no camera is
// an answer, not an error.
int writeCameraList(Streams io, bool json, const std::vector<drivers::CameraInfo>& cameras,
                    const std::vector<drivers::LibcameraInfo>& libcameras = {});

} // namespace rangefinder::cli
