// SPDX-License-Identifier: Apache-2.0
// TurboJPEG decoding of camera MJPEG buffers, strict about truncation and corrupt data.
#include "drivers/camera/mjpeg_decoder.h"

#include <string>

#include <turbojpeg.h>

namespace rangefinder::drivers {

struct MjpegDecoder::Handle {
    tjhandle tj = nullptr;
    ~Handle() {
        if (tj)
            tjDestroy(tj);
    }
};

MjpegDecoder::MjpegDecoder() = default;
MjpegDecoder::~MjpegDecoder() = default;
MjpegDecoder::MjpegDecoder(MjpegDecoder&&) noexcept = default;
MjpegDecoder& MjpegDecoder::operator=(MjpegDecoder&&) noexcept = default;

tl::expected<cv::Mat, std::string> MjpegDecoder::decode(std::span<const std::uint8_t> jpeg,
                                                        int width, int height) {
    if (jpeg.size() < 4 || jpeg[0] != 0xFF || jpeg[1] != 0xD8)
        return tl::unexpected("not a JPEG (" + std::to_string(jpeg.size()) +
                              " bytes, no start-of-image marker)");
    if (!handle_) {
        auto h = std::make_unique<Handle>();
        h->tj = tjInitDecompress();
        if (!h->tj)
            return tl::unexpected(std::string("tjInitDecompress: ") + tjGetErrorStr2(nullptr));
        handle_ = std::move(h);
    }
    tjhandle tj = handle_->tj;
    // TurboJPEG takes a non-const pointer but does not write through it.
    auto* data = const_cast<unsigned char*>(jpeg.data());
    const auto size = static_cast<unsigned long>(jpeg.size());
    int w = 0, h = 0, subsampling = 0, colorspace = 0;
    if (tjDecompressHeader3(tj, data, size, &w, &h, &subsampling, &colorspace) != 0)
        return tl::unexpected(std::string("bad JPEG header: ") + tjGetErrorStr2(tj));
    // A header cut off before its frame marker "succeeds" with a 0x0 image.
    if (w <= 0 || h <= 0)
        return tl::unexpected(std::string("bad JPEG header: no frame size (") +
                              std::to_string(jpeg.size()) + " bytes)");
    if (w != width || h != height)
        return tl::unexpected("JPEG is " + std::to_string(w) + "x" + std::to_string(h) +
                              ", the stream is " + std::to_string(width) + "x" +
                              std::to_string(height));
    cv::Mat bgr(height, width, CV_8UC3);
    // A warning (truncated data, a corrupt Huffman code) still fills the image, with grey:
    // such a frame would give a wrong red mask, so it counts as corrupt.
    if (tjDecompress2(tj, data, size, bgr.data, width, static_cast<int>(bgr.step), height, TJPF_BGR,
                      0) != 0)
        return tl::unexpected(std::string(tjGetErrorCode(tj) == TJERR_WARNING
                                              ? "corrupt JPEG data: "
                                              : "JPEG decode failed: ") +
                              tjGetErrorStr2(tj));
    return bgr;
}

} // namespace rangefinder::drivers
