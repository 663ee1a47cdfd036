// SPDX-License-Identifier: Apache-2.0
// Encoded images for tests, and hostile edits of them: damaged JPEG data, forged header sizes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace rangefinder::test {

using Bytes = std::vector<std::uint8_t>;

// cv::imencode's PNG and JPEG (quality 90) of a BGR frame.
Bytes pngOf(const cv::Mat& bgr);
Bytes jpegOf(const cv::Mat& bgr);

// `count` bytes cut out of the middle of a JPEG's entropy-coded data, its markers and the
// end-of-image marker intact: cv::imdecode still returns a full image (libjpeg warns
// "premature end of data segment" and fills the rest with junk).
Bytes withDataCutOut(Bytes jpeg, std::size_t count = 200);

// The same JPEG or PNG with its header claiming another frame size (the PNG's IHDR CRC
// recomputed, so the forgery is a valid header).
Bytes withJpegSize(Bytes jpeg, int width, int height);
Bytes withPngSize(Bytes png, int width, int height);

std::string asString(const Bytes& bytes);

} // namespace rangefinder::test
