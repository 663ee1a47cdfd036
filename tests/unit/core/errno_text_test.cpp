// SPDX-License-Identifier: Apache-2.0
// core::errnoText: the C library's words for an errno, the same from any thread.
#include <cerrno>
#include <cstddef>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "base/core/errno_text.h"

namespace rangefinder::core {
namespace {

TEST(ErrnoText, SaysWhatTheErrorIs) {
    EXPECT_EQ(errnoText(ENOENT), "No such file or directory");
    EXPECT_EQ(errnoText(EACCES), "Permission denied");
    EXPECT_EQ(errnoText(0), "Success");
}

TEST(ErrnoText, NamesAValueItDoesNotKnow) {
    EXPECT_EQ(errnoText(123456), "Unknown error 123456");
    EXPECT_EQ(errnoText(-5), "Unknown error -5");
}

TEST(ErrnoText, IsTheTextStrerrorGives) {
    for (int e = 0; e < 140; ++e)
        EXPECT_EQ(errnoText(e), std::strerror(e)) << "errno " << e;
}

TEST(ErrnoText, GivesEachThreadItsOwnText) {
    // An unknown value is formatted into a buffer: each thread must read its own number.
    std::vector<std::string> seen(4);
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < seen.size(); ++t)
        threads.emplace_back([&seen, t] {
            const int value = 200000 + static_cast<int>(t);
            for (int i = 0; i < 2000 && seen[t].empty(); ++i)
                if (errnoText(value) != "Unknown error " + std::to_string(value))
                    seen[t] = "wrong text for " + std::to_string(value);
        });
    for (auto& thread : threads)
        thread.join();
    for (const auto& wrong : seen)
        EXPECT_EQ(wrong, "");
}

} // namespace
} // namespace rangefinder::core
