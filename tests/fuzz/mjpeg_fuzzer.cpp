// SPDX-License-Identifier: Apache-2.0
// Fuzzes the MJPEG frame decoder as the camera path calls it: a frame of the negotiated size.
#include <opencv2/core.hpp>

#include "drivers/camera/mjpeg_decoder.h"
#include "tests/fuzz/fuzz_support.h"

using namespace rangefinder;

namespace {

// Whether the decoder returned a frame; what it returns is `size`, BGR.
bool decodeAs(drivers::MjpegDecoder& decoder, std::span<const std::uint8_t> jpeg, cv::Size size) {
    const auto frame = decoder.decode(jpeg, size.width, size.height);
    if (frame)
        fuzz::check(frame->size() == size && frame->type() == CV_8UC3,
                    "a decoded frame of another size or type");
    else
        fuzz::check(!frame.error().empty(), "a refusal without a message");
    return frame.has_value();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // One decoder for every frame, as a camera keeps one.
    static drivers::MjpegDecoder decoder;
    const auto jpeg = fuzz::bytes(data, size);
    const cv::Size vga{640, 480};
    const auto header = decoder.size(jpeg);
    // The camera negotiated 640x480: a frame the header says is another size is refused.
    const bool taken = decodeAs(decoder, jpeg, vga);
    if (header && *header != vga)
        fuzz::check(!taken, "a frame whose header says " + std::to_string(header->width) + "x" +
                                std::to_string(header->height) + " taken as 640x480");
    // And at the header's own size, when that is no larger than a VGA frame.
    if (header && header->width > 0 && header->height > 0 && header->area() <= vga.area())
        decodeAs(decoder, jpeg, *header);
    return 0;
}
