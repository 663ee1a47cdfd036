// SPDX-License-Identifier: Apache-2.0
// The status word of a reading: the contract's vocabulary shared by the CLI, LCD and history.
#pragma once

#include <optional>
#include <string_view>

#include "app/vision/target.h"

namespace rangefinder::ranging {

enum class Status {
    Ok,
    NoTarget,
    TargetCutOff,
    NotRound,
    OutOfRange,
    Inconsistent, // measured, but the cameras (or the methods) disagree: consistency.h
    TooTilted,    // measured, but the disc is turned beyond `[ranging] max_tilt_deg`
    CameraMissing,
    BadInput,
};

std::string_view
toString(Status status); // "ok", "no_target", "target_cut_off", "inconsistent", ...
std::optional<Status> statusFromString(std::string_view word);
Status fromTarget(vision::TargetStatus status);

// A pair that was measured but whose distance is not to be trusted as the reading
// (inconsistent, too_tilted): it keeps its distance, but a reading does not count it.
inline bool withheld(Status s) {
    return s == Status::Inconsistent || s == Status::TooTilted;
}

// Of two failures, the one that tells the user more about what to do: a target that is
// cut off is nearly measurable, a non-round one is there but wrong, no target is nothing.
Status moreInformative(Status a, Status b);

} // namespace rangefinder::ranging
