// SPDX-License-Identifier: Apache-2.0
// V4L2 controls by name (as v4l2-ctl spells them): enumeration and setting through the Sys seam.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <tl/expected.hpp>

#include "drivers/sys/sys.h"

namespace rangefinder::drivers {

struct ControlInfo {
    std::uint32_t id = 0;
    std::string name;       // "exposure_time_absolute": the label lowercased, as v4l2-ctl does
    std::string label;      // the driver's "Exposure Time, Absolute"
    std::uint32_t type = 0; // V4L2_CTRL_TYPE_*
    std::int64_t minimum = 0, maximum = 0, step = 1, defaultValue = 0;
    std::uint32_t flags = 0;
    std::vector<std::pair<std::int64_t, std::string>> menu; // value, name ("manual")
};

// A control to set: by name or id, with the value as a number or a menu entry's name.
struct ControlRequest {
    std::string name; // ignored when id is set
    std::uint32_t id = 0;
    std::string value; // "1", "-3", "manual", "aperture_priority_mode"
};

// "Exposure Time, Absolute" -> "exposure_time_absolute" (v4l2-ctl's name2var).
std::string controlName(std::string_view label);

// Every control of the open node, skipping class headings and disabled ones.
// VIDIOC_QUERY_EXT_CTRL enumeration, VIDIOC_QUERYCTRL where the driver lacks it.
tl::expected<std::vector<ControlInfo>, std::string> listControls(Sys& sys, int fd,
                                                                 std::string_view node);

// Finds a control by name (also the names older kernels used, e.g. exposure_auto for
// auto_exposure) or by id when id != 0.
const ControlInfo* findControl(const std::vector<ControlInfo>& controls,
                               const ControlRequest& request);

// The number a request's value means for this control (a menu entry's name or a number),
// clamped to its range. An error says why it cannot be set.
tl::expected<std::int64_t, std::string> controlValue(const ControlInfo& control,
                                                     std::string_view value);

// Sets one control with VIDIOC_S_EXT_CTRLS (VIDIOC_S_CTRL where the driver lacks it).
tl::expected<void, std::string> setControl(Sys& sys, int fd, std::string_view node,
                                           const ControlInfo& control, std::int64_t value);

// What happened to each requested control, in request order.
struct ControlResult {
    std::string name;
    std::optional<std::int64_t> value; // set to this; empty when it failed
    std::string error;
};

// Looks up and sets every request in order; a missing or refused control is reported in
// its result and the rest are still applied.
std::vector<ControlResult> applyControls(Sys& sys, int fd, std::string_view node,
                                         const std::vector<ControlRequest>& requests);

} // namespace rangefinder::drivers
