// SPDX-License-Identifier: Apache-2.0
// libspng decoding and encoding of PNG files, with the chunk layout checked before decoding.
#include "drivers/camera/png_codec.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <memory>

#include <opencv2/imgproc.hpp>
#include <spng.h>
#include <zlib.h>

namespace rangefinder::drivers {
namespace {

constexpr std::array<std::uint8_t, 8> kSignature{0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
// Decompressed text and ICC profiles are kept in memory while decoding; no frame needs more.
constexpr std::size_t kChunkCacheBytes = std::size_t{16} << 20;

struct CtxFree {
    void operator()(spng_ctx* ctx) const { spng_ctx_free(ctx); }
};
using Ctx = std::unique_ptr<spng_ctx, CtxFree>;

std::uint32_t bigEndian32(const std::uint8_t* p) {
    return std::uint32_t{p[0]} << 24 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[2]} << 8 | p[3];
}

std::string spngError(const char* what, int error) {
    return std::string(what) + ": " + spng_strerror(error);
}

tl::expected<Ctx, std::string> decoder(std::span<const std::uint8_t> png) {
    Ctx ctx(spng_ctx_new(0));
    if (!ctx)
        return tl::unexpected(std::string("cannot decode image: out of memory"));
    spng_set_chunk_limits(ctx.get(), png.size(), kChunkCacheBytes);
    if (const int e = spng_set_png_buffer(ctx.get(), png.data(), png.size()))
        return tl::unexpected(spngError("cannot decode image", e));
    return ctx;
}

tl::expected<cv::Size, std::string> headerSize(spng_ctx* ctx) {
    spng_ihdr ihdr{};
    if (const int e = spng_get_ihdr(ctx, &ihdr))
        return tl::unexpected(spngError("bad PNG header", e));
    // The PNG format caps both at 2^31 - 1, so they fit an int.
    return cv::Size(static_cast<int>(ihdr.width), static_cast<int>(ihdr.height));
}

} // namespace

bool hasPngSignature(std::span<const std::uint8_t> bytes) {
    return bytes.size() >= kSignature.size() &&
           std::equal(kSignature.begin(), kSignature.end(), bytes.begin());
}

std::optional<std::string> pngLayoutError(std::span<const std::uint8_t> png) {
    if (!hasPngSignature(png))
        return "not a PNG (no PNG signature)";
    std::size_t at = kSignature.size();
    while (png.size() - at >= 12) {
        const std::uint64_t length = bigEndian32(&png[at]);
        const std::uint64_t end = at + 12 + length; // length, type, data, CRC
        const auto typeBytes = png.subspan(at + 4, 4);
        const std::string type(typeBytes.begin(), typeBytes.end());
        if (end > png.size())
            return "truncated PNG (chunk " + type + " at byte " + std::to_string(at) +
                   " runs past the end of the file)";
        if (type == "IEND") {
            if (end == png.size())
                return std::nullopt;
            return std::to_string(png.size() - end) +
                   " bytes after the IEND chunk (the PNG ends there; something was appended)";
        }
        at = end;
    }
    return std::string("truncated PNG (no IEND chunk at the end)");
}

tl::expected<cv::Size, std::string> pngSize(std::span<const std::uint8_t> png) {
    auto ctx = decoder(png);
    if (!ctx)
        return tl::unexpected(ctx.error());
    return headerSize(ctx->get());
}

tl::expected<cv::Mat, std::string> decodePng(std::span<const std::uint8_t> png) {
    auto ctx = decoder(png);
    if (!ctx)
        return tl::unexpected(ctx.error());
    auto size = headerSize(ctx->get());
    if (!size)
        return tl::unexpected(size.error());
    cv::Mat image(*size, CV_8UC3);
    const std::size_t bytes = image.total() * image.elemSize();
    if (const int e = spng_decode_image(ctx->get(), image.data, bytes, SPNG_FMT_RGB8, 0))
        return tl::unexpected(spngError("cannot decode image", e));
    cv::cvtColor(image, image, cv::COLOR_RGB2BGR);
    return image;
}

tl::expected<std::vector<std::uint8_t>, std::string> encodePng(const cv::Mat& image) {
    if (image.depth() != CV_8U || (image.channels() != 3 && image.channels() != 1) || image.empty())
        return tl::unexpected("cannot write a " + std::to_string(image.cols) + "x" +
                              std::to_string(image.rows) + " image of OpenCV type " +
                              std::to_string(image.type()) + " as PNG (8-bit BGR or grey only)");
    cv::Mat pixels;
    if (image.channels() == 3)
        cv::cvtColor(image, pixels, cv::COLOR_BGR2RGB);
    else
        pixels = image.isContinuous() ? image : image.clone();
    Ctx ctx(spng_ctx_new(SPNG_CTX_ENCODER));
    if (!ctx)
        return tl::unexpected(std::string("cannot encode PNG: out of memory"));
    spng_set_option(ctx.get(), SPNG_ENCODE_TO_BUFFER, 1);
    // As cv::imwrite's default: the Sub filter, zlib's fastest level, run-length strategy.
    spng_set_option(ctx.get(), SPNG_FILTER_CHOICE, SPNG_FILTER_CHOICE_SUB);
    spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_LEVEL, Z_BEST_SPEED);
    spng_set_option(ctx.get(), SPNG_IMG_COMPRESSION_STRATEGY, Z_RLE);
    spng_ihdr ihdr{};
    ihdr.width = static_cast<std::uint32_t>(pixels.cols);
    ihdr.height = static_cast<std::uint32_t>(pixels.rows);
    ihdr.bit_depth = 8;
    ihdr.color_type =
        pixels.channels() == 3 ? SPNG_COLOR_TYPE_TRUECOLOR : SPNG_COLOR_TYPE_GRAYSCALE;
    if (const int e = spng_set_ihdr(ctx.get(), &ihdr))
        return tl::unexpected(spngError("cannot encode PNG", e));
    if (const int e = spng_encode_image(ctx.get(), pixels.data, pixels.total() * pixels.elemSize(),
                                        SPNG_FMT_PNG, SPNG_ENCODE_FINALIZE))
        return tl::unexpected(spngError("cannot encode PNG", e));
    int error = 0;
    std::size_t length = 0;
    std::unique_ptr<void, decltype(&std::free)> buffer(
        spng_get_png_buffer(ctx.get(), &length, &error), &std::free);
    if (!buffer)
        return tl::unexpected(spngError("cannot encode PNG", error));
    const auto* data = static_cast<const std::uint8_t*>(buffer.get());
    return std::vector<std::uint8_t>(data, data + length);
}

} // namespace rangefinder::drivers
