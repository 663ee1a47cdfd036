// SPDX-License-Identifier: Apache-2.0
// What the fused detector allocates per frame, counted at malloc (this binary interposes it).
#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>

#include <gtest/gtest.h>

#include "app/vision/target.h"
#include "tests/unit/support/synth.h"

#ifndef __SANITIZE_ADDRESS__ // the sanitizers have their own malloc

// glibc's own entry points, which the replacements below forward to.
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
}

namespace {
std::atomic<long> allocations{0};
}

// Every allocation of the process, C++ (operator new calls malloc) and OpenCV's
// (cv::fastMalloc calls posix_memalign) alike, passes here.
extern "C" {
void* malloc(std::size_t n) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t size) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t n) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_realloc(p, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    *out = __libc_memalign(alignment, n);
    return *out ? 0 : ENOMEM;
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_memalign(alignment, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    return __libc_memalign(alignment, n);
}
}

namespace rangefinder::vision {
namespace {

using core::PixelFormat;

// Allocations of one detect(), after a first frame has sized the buffers.
long allocationsOfDetect(const cv::Mat& frame, PixelFormat format, const VisionSettings& s = {}) {
    TargetDetector detector(s);
    detector.detect(frame, format);
    const long before = allocations.load();
    const Detection d = detector.detect(frame, format);
    return allocations.load() - before;
}

TEST(TheFusedDetector, AllocatesNothingForAFrameWithoutRed) {
    const cv::Mat frame = test::paper();
    EXPECT_EQ(allocationsOfDetect(frame, PixelFormat::Bgr), 0);
    EXPECT_EQ(allocationsOfDetect(test::toYuyv(frame), PixelFormat::Yuyv), 0);
}

TEST(TheFusedDetector, AllocatesOnlyTheBlobsContourAndResultsForAFrameWithATarget) {
    cv::Mat frame = test::paper();
    test::drawDisc(frame, {320, 240}, 69, test::kRuby);
    test::drawDisc(frame, {80, 60}, 12, test::kRuby);
    VisionSettings noEdge;
    noEdge.subpixelEdge = false;
    // findContours, convexHull and the blob's vectors (13 here); OpenCV's distanceTransform and
    // boxFilter and the edge's growing vectors (45 more). Nothing grows with the frame.
    const long contour = allocationsOfDetect(test::toYuyv(frame), PixelFormat::Yuyv, noEdge);
    const long withEdge = allocationsOfDetect(test::toYuyv(frame), PixelFormat::Yuyv);
    std::cout << "allocations per frame: " << contour << " (no edge), " << withEdge
              << " (with the edge)\n";
    EXPECT_LE(contour, 20);
    EXPECT_LE(withEdge, contour + 60);
    cv::Mat big = test::paper({1280, 720});
    test::drawDisc(big, {320, 240}, 69, test::kRuby);
    test::drawDisc(big, {80, 60}, 12, test::kRuby);
    EXPECT_EQ(allocationsOfDetect(test::toYuyv(big), PixelFormat::Yuyv), withEdge);
}

} // namespace
} // namespace rangefinder::vision

#else

TEST(TheFusedDetector, HasItsAllocationsCountedOnlyWithoutTheSanitizers) {
    GTEST_SKIP() << "AddressSanitizer replaces malloc";
}

#endif
