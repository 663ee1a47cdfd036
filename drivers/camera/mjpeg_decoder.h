// SPDX-License-Identifier: Apache-2.0
// MJPEG frame decoding to BGR with libjpeg-turbo's TurboJPEG API; any warning means corrupt.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include <opencv2/core/mat.hpp>
#include <tl/expected.hpp>

namespace rangefinder::drivers {

class MjpegDecoder {
public:
    MjpegDecoder();
    ~MjpegDecoder();
    MjpegDecoder(MjpegDecoder&&) noexcept;
    MjpegDecoder& operator=(MjpegDecoder&&) noexcept;

    // Decodes one JPEG into a new BGR image of exactly width x height. A buffer that is not
    // a JPEG, is cut short (libjpeg's "premature end" warning), has corrupt data (any other
    // warning) or another size is refused with a message saying which.
    tl::expected<cv::Mat, std::string> decode(std::span<const std::uint8_t> jpeg, int width,
                                              int height);

private:
    struct Handle;
    std::unique_ptr<Handle> handle_; // created on first use: the constructor allocates nothing
};

} // namespace rangefinder::drivers
