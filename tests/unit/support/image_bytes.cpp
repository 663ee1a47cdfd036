// SPDX-License-Identifier: Apache-2.0
// Byte-level edits of encoded PNG and JPEG images for the hostile-input tests.
#include "tests/unit/support/image_bytes.h"

#include <algorithm>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <zlib.h>

namespace rangefinder::test {
namespace {

void putBigEndian16(Bytes& bytes, std::size_t at, int value) {
    bytes.at(at) = static_cast<std::uint8_t>(value >> 8);
    bytes.at(at + 1) = static_cast<std::uint8_t>(value);
}

void putBigEndian32(Bytes& bytes, std::size_t at, std::uint32_t value) {
    putBigEndian16(bytes, at, static_cast<int>(value >> 16));
    putBigEndian16(bytes, at + 2, static_cast<int>(value & 0xFFFF));
}

// The offset of the first marker 0xFF `code` (a JPEG's SOFn or SOS).
std::size_t markerAt(const Bytes& jpeg, std::initializer_list<std::uint8_t> codes) {
    for (std::size_t i = 2; i + 1 < jpeg.size(); ++i)
        if (jpeg[i] == 0xFF && std::find(codes.begin(), codes.end(), jpeg[i + 1]) != codes.end())
            return i;
    throw std::runtime_error("marker not found in the JPEG");
}

} // namespace

Bytes pngOf(const cv::Mat& bgr) {
    Bytes png;
    cv::imencode(".png", bgr, png);
    return png;
}

Bytes jpegOf(const cv::Mat& bgr) {
    Bytes jpeg;
    cv::imencode(".jpg", bgr, jpeg, {cv::IMWRITE_JPEG_QUALITY, 90});
    return jpeg;
}

Bytes withDataCutOut(Bytes jpeg, std::size_t count) {
    const std::size_t scan = markerAt(jpeg, {0xDA});
    const std::size_t middle = scan + (jpeg.size() - scan) / 2;
    jpeg.erase(jpeg.begin() + static_cast<std::ptrdiff_t>(middle),
               jpeg.begin() + static_cast<std::ptrdiff_t>(middle + count));
    return jpeg;
}

Bytes withJpegSize(Bytes jpeg, int width, int height) {
    const std::size_t sof = markerAt(jpeg, {0xC0, 0xC1, 0xC2});
    putBigEndian16(jpeg, sof + 5, height); // FF Cn, length (2), precision (1), height, width
    putBigEndian16(jpeg, sof + 7, width);
    return jpeg;
}

Bytes withPngSize(Bytes png, int width, int height) {
    // Signature (8), IHDR length (4), "IHDR" at 12, width at 16, height at 20, CRC at 29.
    putBigEndian32(png, 16, static_cast<std::uint32_t>(width));
    putBigEndian32(png, 20, static_cast<std::uint32_t>(height));
    const auto crc = crc32(0L, png.data() + 12, 17);
    putBigEndian32(png, 29, static_cast<std::uint32_t>(crc));
    return png;
}

std::string asString(const Bytes& bytes) {
    return {bytes.begin(), bytes.end()};
}

} // namespace rangefinder::test
