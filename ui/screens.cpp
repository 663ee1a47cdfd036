// SPDX-License-Identifier: Apache-2.0
// The text of every screen, laid out for the display's width and height.
#include "ui/screens.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ui/glyphs.h"

namespace rangefinder::ui {
namespace {

constexpr double kCmPerInch = 2.54;

std::string number(double value, int decimals) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    return buf;
}

// `head` then `tail`. Not `"<" + tail`: GCC 12 at -O2 and above warns -Wrestrict on a short
// literal prepended to a temporary string (a false positive, GCC bug 105651).
std::string joined(std::string_view head, std::string_view tail) {
    std::string s(head);
    s += tail;
    return s;
}

// Text at the left, `right` flush with the right edge.
std::string spread(std::string_view left, std::string_view right, int columns) {
    const int gap = columns - int(left.size()) - int(right.size());
    if (gap < 1)
        return fit(std::string(left) + " " + std::string(right), columns);
    return std::string(left) + std::string(gap, ' ') + std::string(right);
}

Lines frame(Layout layout, Lines lines) {
    lines.resize(layout.rows);
    for (auto& l : lines)
        l = fit(l, layout.columns);
    return lines;
}

// The full wording where it fits, else the short one.
std::string longest(Layout layout, std::string_view full, std::string_view brief) {
    return std::string(int(full.size()) <= layout.columns ? full : brief);
}

std::string unitName(Units units) {
    return units == Units::Inches ? "in" : "cm";
}

double inUnits(double cm, Units units) {
    return units == Units::Inches ? cm / kCmPerInch : cm;
}

} // namespace

std::string fit(std::string_view text, int columns) {
    std::string s(text.substr(0, std::min<std::size_t>(text.size(), columns)));
    s.resize(columns, ' ');
    return s;
}

Lines withUnsentMark(Lines lines) {
    if (lines.empty())
        return lines;
    std::string& row = lines.front();
    for (std::size_t i = row.size(); i-- > 1;)
        if (row[i] == ' ' && row[i - 1] == ' ') {
            row[i] = kUnsent;
            break;
        }
    return lines;
}

std::string formatDistance(double cm, Units units) {
    return number(inUnits(cm, units), 1) + " " + unitName(units);
}

Lines splash(Layout layout, std::string_view version) {
    return frame(layout, {"rangefinder", joined("v", version)});
}

Lines ready(Layout layout, bool continuous) {
    Lines lines{spread("Ready", std::string(1, kCamera) + kCamera, layout.columns),
                continuous ? "Continuous mode" : "Aim, press"};
    if (layout.rows >= 4) {
        lines.push_back("Hold 1s: continuous");
        lines.push_back("Hold 5s: power off");
    }
    return frame(layout, lines);
}

Lines asleep(Layout layout) {
    return frame(layout, {"Asleep", "Press to wake"});
}

Lines measuring(Layout layout, int done, int total) {
    const int width = layout.columns;
    const int filled = total > 0 ? std::clamp(done * width / total, 0, width) : 0;
    return frame(layout,
                 {"Measuring...", std::string(filled, '#') + std::string(width - filled, '.')});
}

Lines result(Layout layout, Units units, const ResultView& v) {
    std::string first;
    switch (v.range) {
    case ResultView::Range::Inside:
        first = formatDistance(v.distanceCm, units);
        break;
    case ResultView::Range::TooNear:
        first = joined("<", number(inUnits(v.spanMinCm, units), 0) + " " + unitName(units));
        break;
    case ResultView::Range::TooFar:
        first = joined(">", number(inUnits(v.spanMaxCm, units), 0) + " " + unitName(units));
        break;
    }
    std::string marks;
    if (v.continuous)
        marks += kContinuous;
    marks += v.saved == ResultView::Saved::Yes ? kSaved : kUnsaved;
    if (v.continuous && v.saved == ResultView::Saved::No)
        marks.pop_back(); // live readings are not stored one by one

    const double pm = inUnits(v.plusMinusCm, units);
    const std::string count = v.note.empty() ? "n=" + std::to_string(v.pairs) : v.note;
    std::string second;
    if (v.range == ResultView::Range::Inside) {
        std::string band = std::string(1, kPlusMinus) + number(pm, pm < 1 ? 2 : 1);
        if (layout.rows >= 4) // room to say which spread it is
            band += v.uncertainty == Uncertainty::ThreeSigma ? " 3s/rt n" : " s/rt n";
        second = spread(band, count, layout.columns);
    } else
        second = spread(v.range == ResultView::Range::TooNear ? "too near" : "too far", count,
                        layout.columns);

    Lines lines{spread(first, marks, layout.columns), second};
    if (layout.rows >= 4) {
        if (v.leftArea && v.rightArea)
            lines.push_back("L " + number(*v.leftArea, 0) + "  R " + number(*v.rightArea, 0) +
                            " px");
        else
            lines.push_back("");
        if (v.saved == ResultView::Saved::Yes && v.id)
            lines.push_back("saved #" + std::to_string(*v.id));
        else if (v.saved == ResultView::Saved::No && !v.continuous)
            lines.push_back("NOT saved");
    }
    return frame(layout, lines);
}

Lines message(Layout layout, Message m) {
    switch (m) {
    case Message::NoTarget:
        return frame(layout, {"No red target", "Aim at the disc"});
    case Message::TargetCutOff:
        return frame(layout, {"Target cut off", "Centre the disc"});
    case Message::NotRound:
        return frame(layout, {"Not round", "Face the disc"});
    case Message::LeftCameraLost:
        return frame(layout,
                     {longest(layout, "Left camera lost", "Left cam lost"), "Check USB cable"});
    case Message::RightCameraLost:
        return frame(layout,
                     {longest(layout, "Right camera lost", "Right cam lost"), "Check USB cable"});
    case Message::CamerasLost:
        return frame(layout, {"Cameras lost", "Check the cables"});
    case Message::Waking:
        return frame(layout, {"Waking cameras", "one moment..."});
    case Message::PoweringOff:
        return frame(layout, {"Powering off", "Release button"});
    case Message::DiskFull:
        return frame(layout, {"Disk full", "Not saving"});
    case Message::NoFrames:
        return frame(layout, {"No frames", "Try again"});
    }
    return frame(layout, {});
}

Lines disagree(Layout layout, Units units, std::optional<double> leftCm,
               std::optional<double> rightCm) {
    if (!leftCm || !rightCm)
        return frame(layout, {"Cameras disagree", "Recalibrate rig"});
    return frame(layout, {"Cameras disagree", "L" + number(inUnits(*leftCm, units), 1) + "  R" +
                                                  number(inUnits(*rightCm, units), 1) + " " +
                                                  unitName(units)});
}

Lines tooTilted(Layout layout, double tiltDeg) {
    return frame(layout, {"Tilted " + number(tiltDeg, 0) + " deg", "Face the disc"});
}

} // namespace rangefinder::ui
