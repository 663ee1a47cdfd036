// SPDX-License-Identifier: Apache-2.0
// Strict, bounded reading of PNG and JPEG files (libspng, TurboJPEG) and PNG writing.
#include "drivers/camera/image_file.h"

#include <cerrno>
#include <fstream>
#include <optional>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "base/core/errno_text.h"
#include "drivers/camera/mjpeg_decoder.h"
#include "drivers/camera/png_codec.h"

namespace rangefinder::drivers {
namespace {

std::string dims(cv::Size size) {
    return std::to_string(size.width) + "x" + std::to_string(size.height);
}

std::string errnoText() {
    return core::errnoText(errno);
}

// One TurboJPEG handle per thread, kept: a replayed dataset loads hundreds of files.
MjpegDecoder& jpegDecoder() {
    thread_local MjpegDecoder decoder;
    return decoder;
}

class Fd {
public:
    explicit Fd(int fd) : fd_(fd) {}
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    ~Fd() {
        if (fd_ >= 0)
            ::close(fd_);
    }
    int get() const { return fd_; }

private:
    int fd_;
};

// Up to `size` bytes from `fd`: fewer if the file shrank while being read (what is there is
// then checked like any file).
tl::expected<std::vector<std::uint8_t>, std::string> readAll(int fd, std::size_t size) {
    std::vector<std::uint8_t> bytes(size);
    std::size_t got = 0;
    while (got < bytes.size()) {
        const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            return tl::unexpected("read error: " + errnoText());
        if (n == 0)
            break;
        got += static_cast<std::size_t>(n);
    }
    bytes.resize(got);
    return bytes;
}

// The whole of a regular file no larger than kMaxImageFileBytes. A device or FIFO is refused
// before it is opened (opening some devices does something); O_NONBLOCK and the fstat after
// open cover one swapped in between, so nothing here waits for a writer.
tl::expected<std::vector<std::uint8_t>, std::string>
readBounded(const std::filesystem::path& path) {
    struct stat before {};
    if (::stat(path.c_str(), &before) == 0 && !S_ISREG(before.st_mode))
        return tl::unexpected(std::string("not a regular file"));
    const Fd fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK | O_NOCTTY));
    if (fd.get() < 0)
        return tl::unexpected("cannot open: " + errnoText());
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0)
        return tl::unexpected("cannot stat: " + errnoText());
    if (!S_ISREG(st.st_mode))
        return tl::unexpected(std::string("not a regular file"));
    const auto size = static_cast<std::uintmax_t>(st.st_size);
    if (size > kMaxImageFileBytes)
        return tl::unexpected(std::to_string(size) + " bytes, more than an image file may have (" +
                              std::to_string(kMaxImageFileBytes >> 20) + " MiB)");
    return readAll(fd.get(), static_cast<std::size_t>(size));
}

// SOI and the first marker: every JPEG starts so.
bool hasJpegStart(const std::vector<std::uint8_t>& bytes) {
    return bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF;
}

// A JPEG ends with its end-of-image marker; some encoders pad after it with zero bytes.
std::optional<std::string> jpegLayoutError(const std::vector<std::uint8_t>& bytes) {
    auto end = bytes.end();
    while (end != bytes.begin() && *(end - 1) == 0)
        --end;
    if (end - bytes.begin() < 4 || *(end - 2) != 0xFF || *(end - 1) != 0xD9)
        return "truncated JPEG (no end-of-image marker)";
    return std::nullopt;
}

std::optional<std::string> limitError(cv::Size size) {
    if (size.width <= 0 || size.height <= 0)
        return "zero-size image (" + dims(size) + ")";
    if (size.width <= kMaxImageSide && size.height <= kMaxImageSide &&
        std::int64_t{size.width} * size.height <= kMaxImagePixels)
        return std::nullopt;
    return "the header says " + dims(size) + ", larger than an image may be (at most " +
           std::to_string(kMaxImageSide) + " pixels a side and " + std::to_string(kMaxImagePixels) +
           " in all)";
}

tl::expected<ImageFile, std::string> checkImage(ImageFile file) {
    const bool png = hasPngSignature(file.bytes);
    if (!png && !hasJpegStart(file.bytes))
        return tl::unexpected(std::string("not a PNG or JPEG image"));
    file.format = png ? ImageFormat::Png : ImageFormat::Jpeg;
    if (auto bad = png ? pngLayoutError(file.bytes) : jpegLayoutError(file.bytes))
        return tl::unexpected(*bad);
    auto size = png ? pngSize(file.bytes) : jpegDecoder().size(file.bytes);
    if (!size)
        return tl::unexpected(size.error());
    if (auto tooLarge = limitError(*size))
        return tl::unexpected(*tooLarge);
    file.size = *size;
    return file;
}

} // namespace

tl::expected<ImageFile, std::string> readImageFile(const std::filesystem::path& path) {
    auto bytes = readBounded(path);
    if (!bytes)
        return tl::unexpected(path.string() + ": " + bytes.error());
    return checkImageFile(path, std::move(*bytes));
}

tl::expected<ImageFile, std::string> checkImageFile(const std::filesystem::path& path,
                                                    std::vector<std::uint8_t> bytes) {
    if (bytes.empty())
        return tl::unexpected(path.string() + ": empty file (0 bytes)");
    auto file = checkImage(ImageFile{path, ImageFormat::Png, {}, std::move(bytes)});
    if (!file)
        return tl::unexpected(path.string() + ": " + file.error());
    return file;
}

tl::expected<cv::Mat, std::string> decodeImage(const ImageFile& file) {
    auto image = file.format == ImageFormat::Png
                     ? decodePng(file.bytes)
                     : jpegDecoder().decode(file.bytes, file.size.width, file.size.height);
    if (!image)
        return tl::unexpected(file.path.string() + ": " + image.error());
    return image;
}

tl::expected<cv::Mat, std::string> loadImage(const std::filesystem::path& path) {
    auto file = readImageFile(path);
    if (!file)
        return tl::unexpected(file.error());
    return decodeImage(*file);
}

tl::expected<std::pair<cv::Mat, cv::Mat>, std::string>
loadImagePair(const std::filesystem::path& left, const std::filesystem::path& right) {
    auto l = readImageFile(left);
    if (!l)
        return tl::unexpected(l.error());
    auto r = readImageFile(right);
    if (!r)
        return tl::unexpected(r.error());
    if (l->size != r->size)
        return tl::unexpected(left.string() + " is " + dims(l->size) + " but " + right.string() +
                              " is " + dims(r->size) + ": a stereo pair must have one size");
    auto leftImage = decodeImage(*l);
    if (!leftImage)
        return tl::unexpected(leftImage.error());
    auto rightImage = decodeImage(*r);
    if (!rightImage)
        return tl::unexpected(rightImage.error());
    return std::pair{std::move(*leftImage), std::move(*rightImage)};
}

tl::expected<void, std::string> writePng(const std::filesystem::path& path, const cv::Mat& image) {
    auto png = encodePng(image);
    if (!png)
        return tl::unexpected(path.string() + ": " + png.error());
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(png->data()),
              static_cast<std::streamsize>(png->size()));
    if (!out.flush())
        return tl::unexpected(path.string() + ": cannot write: " + errnoText());
    return {};
}

} // namespace rangefinder::drivers
