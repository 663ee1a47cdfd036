// SPDX-License-Identifier: Apache-2.0
// Fuzzes the image loader: the PNG and JPEG file checks (checkImageFile) and their decoding.
#include <opencv2/core.hpp>

#include "drivers/camera/image_file.h"
#include "tests/fuzz/fuzz_support.h"

using namespace rangefinder;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    auto file = drivers::checkImageFile("fuzz.img", std::vector<std::uint8_t>(data, data + size));
    if (!file) {
        fuzz::check(file.error().starts_with("fuzz.img: "), "error: " + file.error());
        return 0;
    }
    fuzz::check(file->size.width > 0 && file->size.height > 0 &&
                    file->size.width <= drivers::kMaxImageSide &&
                    file->size.height <= drivers::kMaxImageSide &&
                    std::int64_t{file->size.width} * file->size.height <= drivers::kMaxImagePixels,
                "a size beyond the limits accepted");
    const auto image = drivers::decodeImage(*file);
    if (!image) {
        fuzz::check(image.error().starts_with("fuzz.img: "), "error: " + image.error());
        return 0;
    }
    fuzz::check(image->size() == file->size && image->type() == CV_8UC3,
                "the decoded image is not the header's size in BGR");
    return 0;
}
