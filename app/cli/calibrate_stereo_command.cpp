// SPDX-License-Identifier: Apache-2.0
// `rangefinder calibrate-stereo --dataset DIR --board 9x6 --square-mm S --out PROFILE.toml`:
// both cameras and the rig from chessboard pairs, printed and written to a profile.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <vector>

#include <opencv2/calib3d.hpp>

#include "app/cli/cli.h"
#include "app/cli/commands.h"
#include "app/cli/measure_dataset.h"
#include "app/cli/output.h"
#include "app/config/profile.h"
#include "app/vision/chessboard.h"
#include "drivers/camera/image_file.h"

namespace rangefinder::cli {
namespace {

struct StereoOptions {
    std::string dataset, board, out;
    double squareMm = 0;
};

std::optional<cv::Size> parseBoard(const std::string& text) {
    const auto x = text.find_first_of("xX");
    if (x == std::string::npos)
        return std::nullopt;
    int w = 0, h = 0;
    const char* begin = text.data();
    const auto a = std::from_chars(begin, begin + x, w);
    const auto b = std::from_chars(begin + x + 1, begin + text.size(), h);
    if (a.ec != std::errc() || a.ptr != begin + x || b.ec != std::errc() ||
        b.ptr != begin + text.size() || w < 2 || h < 2 || w > 50 || h > 50)
        return std::nullopt;
    return cv::Size(w, h);
}

void writeCalibration(std::ostream& out, const ranging::StereoCalibration& c) {
    char line[256];
    std::snprintf(line, sizeof line, "%-7s %9s %9s %8s %8s %9s %9s %9s %9s %8s\n", "camera",
                  "fx(px)", "fy(px)", "cx(px)", "cy(px)", "k1", "k2", "p1", "p2", "RMS(px)");
    out << line;
    for (const auto& [name, k] : {std::pair{"left", &c.left}, std::pair{"right", &c.right}}) {
        std::snprintf(line, sizeof line,
                      "%-7s %9.2f %9.2f %8.2f %8.2f %9.5f %9.5f %9.6f %9.6f %8.3f\n", name, k->fx(),
                      k->fy(), k->cx(), k->cy(), k->distortion[0], k->distortion[1],
                      k->distortion[2], k->distortion[3], k->rmsPx);
        out << line;
        std::snprintf(line, sizeof line, "%-7s %9.2f %9.2f %8.2f %8.2f\n", "  +-", k->sigma[0],
                      k->sigma[1], k->sigma[2], k->sigma[3]);
        out << line;
    }
    cv::Vec3d rvec;
    cv::Rodrigues(c.rotation, rvec);
    const double angle = cv::norm(rvec) * 180 / std::numbers::pi;
    std::snprintf(line, sizeof line,
                  "stereo RMS reprojection error %.3f px; baseline %.3f mm (T = %.3f, %.3f, %.3f "
                  "mm); cameras turned %.3f degrees from each other\n",
                  c.rmsStereoPx, c.baselineMm(), c.translationMm[0], c.translationMm[1],
                  c.translationMm[2], angle);
    out << line;
    out << c.views << " views, boards tilted up to " << fixed(c.maxTiltDeg, 1) << " degrees; span "
        << fixed(c.span.minCm, 0) << "-" << fixed(c.span.maxCm, 0) << " cm; " << c.imageSize.width
        << "x" << c.imageSize.height << " frames\n";
}

int calibrateStereo(const StereoOptions& opt, Streams io) {
    const auto pattern = parseBoard(opt.board);
    if (!pattern) {
        io.err << "rangefinder calibrate-stereo: --board '" << opt.board
               << "' is not COLSxROWS inner corners, like 9x6\n";
        return kBadInput;
    }
    auto dataset = drivers::readManifest(opt.dataset);
    if (!dataset) {
        io.err << "rangefinder calibrate-stereo: " << dataset.error() << "\n";
        return kBadInput;
    }
    std::vector<ranging::BoardView> views;
    std::vector<std::string> missing;
    cv::Size size;
    for (const drivers::DatasetRow& row : dataset->rows) {
        const std::string where = dataset->manifest.string() + ":" + std::to_string(row.line);
        auto images = drivers::loadImagePair(dataset->leftPath(row), dataset->rightPath(row));
        if (!images) {
            io.err << "rangefinder calibrate-stereo: " << where << ": " << images.error() << "\n";
            return kBadInput;
        }
        if (views.empty() && missing.empty())
            size = images->first.size();
        else if (images->first.size() != size) {
            io.err << "rangefinder calibrate-stereo: " << where << ": the frames are "
                   << images->first.cols << "x" << images->first.rows << ", the first pair's "
                   << size.width << "x" << size.height << "\n";
            return kBadInput;
        }
        auto left = vision::findChessboard(images->first, *pattern);
        auto right = vision::findChessboard(images->second, *pattern);
        if (left && right)
            views.push_back({std::move(*left), std::move(*right)});
        else
            missing.push_back("line " + std::to_string(row.line) + " (" +
                              (left    ? "right"
                               : right ? "left"
                                       : "both") +
                              ")");
    }
    io.out << "board " << pattern->width << "x" << pattern->height << " found in both frames of "
           << views.size() << " of " << dataset->rows.size() << " pairs";
    for (std::size_t i = 0; i < missing.size(); ++i)
        io.out << (i == 0 ? "; not in " : ", ") << missing[i];
    io.out << "\n";
    auto calibration = ranging::calibrateStereo(views, *pattern, opt.squareMm, size);
    if (!calibration) {
        io.err << "rangefinder calibrate-stereo: " << dataset->manifest.string() << ": "
               << calibration.error() << "\n";
        return kBadInput;
    }
    calibration->dataset = opt.dataset;
    writeCalibration(io.out, *calibration);
    auto written = config::updateProfile(opt.out, *calibration);
    if (!written) {
        io.err << "rangefinder calibrate-stereo: " << written.error() << "\n";
        return kBadInput;
    }
    io.out << "wrote " << opt.out << " ([stereo]" << (written->area ? "; its [area] kept" : "")
           << ")\n";
    return kMeasured;
}

} // namespace

void addCalibrateStereoCommand(CLI::App& app, Action& action) {
    auto opt = std::make_shared<StereoOptions>();
    CLI::App* cmd = app.add_subcommand(
        "calibrate-stereo", "Calibrate both cameras and the rig from chessboard pairs and write "
                            "them to a profile");
    cmd->add_option("--dataset", opt->dataset,
                    "Dataset folder with manifest.csv (left,right; actual_cm empty): a chessboard "
                    "in both frames, at different distances and tilts")
        ->required();
    cmd->add_option("--board", opt->board, "Inner corners of the chessboard, COLSxROWS (9x6)")
        ->required();
    cmd->add_option("--square-mm", opt->squareMm, "Side of a square, mm")
        ->required()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--out", opt->out,
                    "Profile to write (TOML); an existing profile keeps its [area] tables")
        ->required();
    cmd->footer("Exit codes: 0 written, 2 usage or bad input (too few boards found, boards all "
                "fronto-parallel, a bad fit, an unwritable profile).");
    cmd->callback(
        [opt, &action] { action = [opt](Streams io) { return calibrateStereo(*opt, io); }; });
}

} // namespace rangefinder::cli
