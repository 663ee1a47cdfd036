// SPDX-License-Identifier: Apache-2.0
// JPEG decoding to BGR with libjpeg-turbo's TurboJPEG API (camera frames and files); any warning
// means corrupt.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include <opencv2/core/mat.hpp>
#include <tl/expected.hpp>

namespace rangefinder::drivers {

// The one JPEG decoder: camera MJPEG frames and dataset files alike.
class MjpegDecoder {
public:
    MjpegDecoder();
    ~MjpegDecoder();
    MjpegDecoder(MjpegDecoder&&) noexcept;
    MjpegDecoder& operator=(MjpegDecoder&&) noexcept;

    // The frame size in the JPEG's header, read without decoding (a file's size is checked
    // against the limits before anything is allocated for its pixels).
    tl::expected<cv::Size, std::string> size(std::span<const std::uint8_t> jpeg);

    // Decodes one JPEG into a new BGR image of exactly width x height. A buffer that is not
    // a JPEG, is cut short (libjpeg's "premature end" warning), has corrupt data (any other
    // warning; decoding stops at the first) or another size is refused with a message saying
    // which. Progressive JPEGs with an unreasonable number of scans are refused too.
    tl::expected<cv::Mat, std::string> decode(std::span<const std::uint8_t> jpeg, int width,
                                              int height);

private:
    tl::expected<void*, std::string> turbojpeg(); // the TurboJPEG handle, made on first use

    struct Handle;
    std::unique_ptr<Handle> handle_; // created on first use: the constructor allocates nothing
};

} // namespace rangefinder::drivers
