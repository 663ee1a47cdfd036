// SPDX-License-Identifier: Apache-2.0
// PNG with libspng: the frame size from the header, a strict decode to BGR, a lossless encode.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <tl/expected.hpp>

namespace rangefinder::drivers {

// Whether the bytes start with the PNG signature.
bool hasPngSignature(std::span<const std::uint8_t> bytes);

// What is wrong with the chunk layout from the signature to IEND, or nullopt when it is
// sound: "truncated PNG (...)" when a chunk runs past the end or IEND never comes, "N bytes
// after the IEND chunk" when something follows it. Reads no pixel data.
std::optional<std::string> pngLayoutError(std::span<const std::uint8_t> png);

// The width and height in the IHDR chunk, without decoding.
tl::expected<cv::Size, std::string> pngSize(std::span<const std::uint8_t> png);

// Decodes to 8-bit BGR with the pixels cv::imdecode(IMREAD_COLOR) gives: grey replicated,
// palettes expanded, alpha and tRNS dropped, 16-bit samples cut to their high byte, no gamma.
// Every CRC and the zlib checksum are checked. Check the size (pngSize) before calling: the
// decoder allocates width x height x 3 bytes.
tl::expected<cv::Mat, std::string> decodePng(std::span<const std::uint8_t> png);

// Encodes an 8-bit BGR (CV_8UC3) or grey (CV_8UC1) image losslessly; anything else is refused.
tl::expected<std::vector<std::uint8_t>, std::string> encodePng(const cv::Mat& image);

} // namespace rangefinder::drivers
