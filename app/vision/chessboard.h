// SPDX-License-Identifier: Apache-2.0
// Finding a calibration chessboard's inner corners in a frame, to a fraction of a pixel.
#pragma once

#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace rangefinder::vision {

// The pattern's inner corners (cols x rows, OpenCV's order: row by row), refined by
// cv::cornerSubPix in a window sized to the squares; nullopt when the whole pattern is not
// found. Accepts a BGR (CV_8UC3) or grey (CV_8UC1) frame.
std::optional<std::vector<cv::Point2f>> findChessboard(const cv::Mat& frame, cv::Size pattern);

} // namespace rangefinder::vision
