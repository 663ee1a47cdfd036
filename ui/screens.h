// SPDX-License-Identifier: Apache-2.0
// What the LCD shows: splash, ready, progress, result and messages, for 16x2 and 20x4.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rangefinder::ui {

enum class Units { Centimetres, Inches };

struct Layout {
    int columns = 16;
    int rows = 2;
};

// One string per row, exactly `columns` characters each (glyph codes count as one).
using Lines = std::vector<std::string>;

enum class Uncertainty {
    StandardError, // s / sqrt(n): the spread of the mean (the robot paper's x +- s_x)
    ThreeSigma,    // 3 s / sqrt(n)
};

struct ResultView {
    enum class Range { Inside, TooNear, TooFar };
    enum class Saved { Yes, No };

    double distanceCm = 0;
    double plusMinusCm = 0; // already the chosen uncertainty
    Uncertainty uncertainty = Uncertainty::StandardError;
    int pairs = 0; // pairs that gave a distance
    Range range = Range::Inside;
    double spanMinCm = 25, spanMaxCm = 50;
    Saved saved = Saved::Yes;
    std::optional<std::int64_t> id; // history row, when saved
    bool continuous = false;
    std::optional<double> leftArea, rightArea; // shown on 4-row displays
    std::string note; // replaces the count on the second line ("disk full")
};

enum class Message {
    NoTarget,
    TargetCutOff,
    NotRound,
    LeftCameraLost,
    RightCameraLost,
    CamerasLost,
    Waking,
    PoweringOff,
    DiskFull,
    NoFrames, // the cameras stream but no pair arrived in time
};

Lines splash(Layout layout, std::string_view version);
Lines ready(Layout layout, bool continuous);
Lines asleep(Layout layout); // the cameras are off to save the battery
Lines measuring(Layout layout, int done, int total);
Lines result(Layout layout, Units units, const ResultView& view);
Lines message(Layout layout, Message message);
// An inconsistent reading: "Cameras disagree", then each camera's own distance when both have
// one ("L28.1  R36.4 cm"), else what to do ("Recalibrate rig": the methods disagree).
Lines disagree(Layout layout, Units units, std::optional<double> leftCm,
               std::optional<double> rightCm);
// A too_tilted reading: "Tilted 52 deg" (its mean tilt, whole degrees), then "Face the disc".
Lines tooTilted(Layout layout, double tiltDeg);

// `lines` with the "not yet sent" mark (kUnsent) in the first row's rightmost free cell
// that has a space on its left, so it never touches text: "37.4 cm     ^" before the tick.
// A first row with no such cell is left as it is.
Lines withUnsentMark(Lines lines);

// "37.4 cm" / "14.7 in" with one decimal.
std::string formatDistance(double cm, Units units);

// A line padded with spaces or cut to `columns`.
std::string fit(std::string_view text, int columns);

} // namespace rangefinder::ui
