// SPDX-License-Identifier: Apache-2.0
// Image files (PNG, JPEG): read within documented limits, checked before decoding, written as PNG.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <tl/expected.hpp>

namespace rangefinder::drivers {

// The largest image a file may hold: at most 8192 pixels a side and 16 777 216 pixels in all
// (4096 x 4096, 48 MiB as BGR), in a file of at most 128 MiB. Anything larger is refused from
// its header, before memory is taken for its pixels.
inline constexpr int kMaxImageSide = 8192;
inline constexpr std::int64_t kMaxImagePixels = std::int64_t{4096} * 4096;
inline constexpr std::uintmax_t kMaxImageFileBytes = std::uintmax_t{128} << 20;

enum class ImageFormat { Png, Jpeg };

// A PNG or JPEG file read into memory with its layout and header checked, not yet decoded.
struct ImageFile {
    std::filesystem::path path;
    ImageFormat format = ImageFormat::Png;
    cv::Size size;                   // from the header
    std::vector<std::uint8_t> bytes; // the whole file
};

// Reads a file and checks it without decoding. Refuses, with a message that starts with the
// path: a missing or unreadable file, one that is not a regular file, an empty one, one larger
// than kMaxImageFileBytes, one that is neither PNG nor JPEG, a truncated PNG (a chunk runs past
// the end, or no IEND) or one with bytes after IEND, a JPEG without its end-of-image marker
// (zero padding after it is allowed), a bad header, and a frame size beyond the limits above.
tl::expected<ImageFile, std::string> readImageFile(const std::filesystem::path& path);
// The same checks on a file's bytes already read (the seam of tests/fuzz); `path` names it.
tl::expected<ImageFile, std::string> checkImageFile(const std::filesystem::path& path,
                                                    std::vector<std::uint8_t> bytes);

// Decodes to 8-bit BGR, the pixels cv::imdecode(IMREAD_COLOR) gives: PNG with libspng, JPEG
// with MjpegDecoder (the camera path's; any libjpeg warning means corrupt data). EXIF
// orientation is not applied (the cameras' frames carry none). Messages start with the path.
tl::expected<cv::Mat, std::string> decodeImage(const ImageFile& file);

// readImageFile, then decodeImage.
tl::expected<cv::Mat, std::string> loadImage(const std::filesystem::path& path);

// Both images of a stereo pair: both files are read and their header sizes compared before
// either is decoded ("L is 640x480 but R is 320x240: a stereo pair must have one size").
tl::expected<std::pair<cv::Mat, cv::Mat>, std::string>
loadImagePair(const std::filesystem::path& left, const std::filesystem::path& right);

// Writes an 8-bit BGR or grey image as a lossless PNG (encodePng), replacing `path`.
tl::expected<void, std::string> writePng(const std::filesystem::path& path, const cv::Mat& image);

} // namespace rangefinder::drivers
