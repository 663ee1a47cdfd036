// SPDX-License-Identifier: Apache-2.0
// TurboJPEG decoding of camera MJPEG buffers, strict about truncation and corrupt data.
#include "drivers/camera/mjpeg_decoder.h"

#include <string>
#include <string_view>

#include <turbojpeg.h>

namespace rangefinder::drivers {

struct MjpegDecoder::Handle {
    tjhandle tj = nullptr;
    Handle() = default;
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() {
        if (tj)
            tjDestroy(tj);
    }
};

namespace {

// libjpeg's warnings say "Corrupt JPEG data: premature end of data segment" or "Premature
// end of JPEG file"; say it once.
std::string failure(tjhandle handle) {
    std::string text = tjGetErrorStr2(handle);
    if (tjGetErrorCode(handle) != TJERR_WARNING)
        return "JPEG decode failed: " + text;
    constexpr std::string_view kLibjpegPrefix = "Corrupt JPEG data: ";
    if (text.starts_with(kLibjpegPrefix))
        text.erase(0, kLibjpegPrefix.size());
    return "corrupt JPEG data: " + text;
}

} // namespace

MjpegDecoder::MjpegDecoder() = default;
MjpegDecoder::~MjpegDecoder() = default;
MjpegDecoder::MjpegDecoder(MjpegDecoder&&) noexcept = default;
MjpegDecoder& MjpegDecoder::operator=(MjpegDecoder&&) noexcept = default;

tl::expected<void*, std::string> MjpegDecoder::turbojpeg() {
    if (!handle_) {
        auto h = std::make_unique<Handle>();
        h->tj = tjInitDecompress();
        if (!h->tj)
            return tl::unexpected(std::string("tjInitDecompress: ") + tjGetErrorStr2(nullptr));
        handle_ = std::move(h);
    }
    return handle_->tj;
}

tl::expected<cv::Size, std::string> MjpegDecoder::size(std::span<const std::uint8_t> jpeg) {
    if (jpeg.size() < 4 || jpeg[0] != 0xFF || jpeg[1] != 0xD8)
        return tl::unexpected("not a JPEG (" + std::to_string(jpeg.size()) +
                              " bytes, no start-of-image marker)");
    auto handle = turbojpeg();
    if (!handle)
        return tl::unexpected(handle.error());
    // TurboJPEG takes a non-const pointer but does not write through it.
    auto* data = const_cast<unsigned char*>(jpeg.data());
    int w = 0, h = 0, subsampling = 0, colorspace = 0;
    if (tjDecompressHeader3(*handle, data, static_cast<unsigned long>(jpeg.size()), &w, &h,
                            &subsampling, &colorspace) != 0)
        return tl::unexpected(std::string("bad JPEG header: ") + tjGetErrorStr2(*handle));
    // A header cut off before its frame marker "succeeds" with a 0x0 image.
    if (w <= 0 || h <= 0)
        return tl::unexpected(std::string("bad JPEG header: no frame size (") +
                              std::to_string(jpeg.size()) + " bytes)");
    return cv::Size(w, h);
}

tl::expected<cv::Mat, std::string> MjpegDecoder::decode(std::span<const std::uint8_t> jpeg,
                                                        int width, int height) {
    const auto header = size(jpeg);
    if (!header)
        return tl::unexpected(header.error());
    if (header->width != width || header->height != height)
        return tl::unexpected("JPEG is " + std::to_string(header->width) + "x" +
                              std::to_string(header->height) + ", the stream is " +
                              std::to_string(width) + "x" + std::to_string(height));
    tjhandle handle = handle_->tj;
    auto* data = const_cast<unsigned char*>(jpeg.data());
    cv::Mat bgr(height, width, CV_8UC3);
    // A warning (truncated data, a corrupt Huffman code) would still fill the image, with
    // grey: such a frame would give a wrong red mask, so it counts as corrupt.
    if (tjDecompress2(handle, data, static_cast<unsigned long>(jpeg.size()), bgr.data, width,
                      static_cast<int>(bgr.step), height, TJPF_BGR,
                      TJFLAG_STOPONWARNING | TJFLAG_LIMITSCANS) != 0)
        return tl::unexpected(failure(handle));
    return bgr;
}

} // namespace rangefinder::drivers
