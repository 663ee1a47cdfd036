// SPDX-License-Identifier: Apache-2.0
// cv::findChessboardCorners then cv::cornerSubPix, with the window chosen from the pattern.
#include "app/vision/chessboard.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace rangefinder::vision {

std::optional<std::vector<cv::Point2f>> findChessboard(const cv::Mat& frame, cv::Size pattern) {
    if (frame.empty() || pattern.width < 2 || pattern.height < 2)
        return std::nullopt;
    cv::Mat grey;
    if (frame.type() == CV_8UC3)
        cv::cvtColor(frame, grey, cv::COLOR_BGR2GRAY);
    else if (frame.type() == CV_8UC1)
        grey = frame;
    else
        return std::nullopt;
    std::vector<cv::Point2f> corners;
    const int flags =
        cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK;
    if (!cv::findChessboardCorners(grey, pattern, corners, flags) ||
        corners.size() != static_cast<std::size_t>(pattern.area()))
        return std::nullopt;
    // The refinement window must stay inside one square around its corner: a little less
    // than half the shortest distance between neighbouring corners.
    double spacing = std::numeric_limits<double>::infinity();
    for (int r = 0; r < pattern.height; ++r)
        for (int c = 0; c < pattern.width; ++c) {
            const cv::Point2f p = corners[r * pattern.width + c];
            if (c + 1 < pattern.width)
                spacing = std::min(spacing, cv::norm(corners[r * pattern.width + c + 1] - p));
            if (r + 1 < pattern.height)
                spacing = std::min(spacing, cv::norm(corners[(r + 1) * pattern.width + c] - p));
        }
    const int half = std::clamp(static_cast<int>(std::floor(0.4 * spacing)), 2, 11);
    cv::cornerSubPix(grey, corners, {half, half}, {-1, -1},
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
    return corners;
}

} // namespace rangefinder::vision
