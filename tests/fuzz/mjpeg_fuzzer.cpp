// SPDX-License-Identifier: Apache-2.0
// Fuzzes the MJPEG frame decoder as the camera path calls it: a frame of the negotiated size.
#include <opencv2/core.hpp>

#include "drivers/camera/mjpeg_decoder.h"
#include "tests/fuzz/fuzz_support.h"

using namespace rangefinder;

namespace {

void decodeAs(drivers::MjpegDecoder& decoder, std::span<const std::uint8_t> jpeg, cv::Size size) {
    const auto frame = decoder.decode(jpeg, size.width, size.height);
    if (frame)
        fuzz::check(frame->size() == size && frame->type() == CV_8UC3,
                    "a decoded frame of another size or type");
    else
        fuzz::check(!frame.error().empty(), "a refusal without a message");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // One decoder for every frame, as a camera keeps one.
    static drivers::MjpegDecoder decoder;
    const auto jpeg = fuzz::bytes(data, size);
    // The camera negotiated 640x480: a frame the header says is another size is refused.
    decodeAs(decoder, jpeg, {640, 480});
    // And at the header's own size, when that is no larger than a VGA frame.
    if (const auto header = decoder.size(jpeg);
        header && header->width > 0 && header->height > 0 && header->area() <= 640 * 480)
        decodeAs(decoder, jpeg, *header);
    return 0;
}
