// SPDX-License-Identifier: Apache-2.0
// Status words and their mapping from the vision stage.
#include "app/ranging/status.h"

#include <array>
#include <utility>

namespace rangefinder::ranging {
namespace {

constexpr std::array<std::pair<Status, std::string_view>, 9> kWords{{
    {Status::Ok, "ok"},
    {Status::NoTarget, "no_target"},
    {Status::TargetCutOff, "target_cut_off"},
    {Status::NotRound, "not_round"},
    {Status::OutOfRange, "out_of_range"},
    {Status::Inconsistent, "inconsistent"},
    {Status::TooTilted, "too_tilted"},
    {Status::CameraMissing, "camera_missing"},
    {Status::BadInput, "bad_input"},
}};

int rank(Status s) {
    switch (s) {
    case Status::BadInput:
        return 8;
    case Status::CameraMissing:
        return 7;
    case Status::TargetCutOff:
        return 6;
    case Status::NotRound:
        return 5;
    case Status::NoTarget:
        return 4;
    case Status::TooTilted:
        return 3;
    case Status::Inconsistent:
        return 2;
    case Status::OutOfRange:
        return 1;
    case Status::Ok:
        return 0;
    }
    return 0;
}

} // namespace

std::string_view toString(Status status) {
    for (const auto& [s, word] : kWords)
        if (s == status)
            return word;
    return "unknown";
}

std::optional<Status> statusFromString(std::string_view word) {
    for (const auto& [s, w] : kWords)
        if (w == word)
            return s;
    return std::nullopt;
}

Status fromTarget(vision::TargetStatus status) {
    switch (status) {
    case vision::TargetStatus::Ok:
        return Status::Ok;
    case vision::TargetStatus::NoTarget:
        return Status::NoTarget;
    case vision::TargetStatus::CutOff:
        return Status::TargetCutOff;
    case vision::TargetStatus::NotRound:
        return Status::NotRound;
    }
    return Status::BadInput;
}

Status moreInformative(Status a, Status b) {
    return rank(b) > rank(a) ? b : a;
}

} // namespace rangefinder::ranging
