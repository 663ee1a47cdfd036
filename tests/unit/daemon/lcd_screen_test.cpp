// SPDX-License-Identifier: Apache-2.0
// Tests of the LCD adapter: glyphs loaded, errors survived, failed updates retried.
#include <cerrno>

#include <gtest/gtest.h>

#include "app/daemon/lcd_screen.h"
#include "ui/glyphs.h"

namespace rangefinder::daemon {
namespace {

struct FlakyDisplay : drivers::CharDisplay {
    int failuresLeft = 0;
    int opens = 0, glyphs = 0;
    std::vector<std::string> glass;
    std::string name() const override { return "flaky"; }
    int columns() const override { return 16; }
    int rows() const override { return 2; }
    tl::expected<void, drivers::DeviceError> open() override {
        ++opens;
        return fail();
    }
    tl::expected<void, drivers::DeviceError> show(const std::vector<std::string>& lines) override {
        if (auto r = fail(); !r)
            return r;
        glass = lines;
        return {};
    }
    tl::expected<void, drivers::DeviceError> defineGlyph(int, const std::array<std::uint8_t, 8>&,
                                                         std::string_view) override {
        ++glyphs;
        return {};
    }
    void setBacklight(bool) override {}
    tl::expected<void, drivers::DeviceError> fail() {
        if (failuresLeft > 0) {
            --failuresLeft;
            return tl::unexpected(drivers::deviceError(EREMOTEIO, "/dev/i2c-1: Remote I/O error"));
        }
        return {};
    }
};

TEST(TheLcdScreen, LoadsTheUiGlyphsWhenItOpens) {
    FlakyDisplay d;
    LcdScreen screen(d);
    EXPECT_TRUE(screen.open());
    EXPECT_EQ(d.glyphs, int(ui::glyphs().size()));
}

TEST(TheLcdScreen, KeepsTheScreenThroughAnI2cErrorAndRetriesIt) {
    FlakyDisplay d;
    LcdScreen screen(d);
    ASSERT_TRUE(screen.open());
    d.failuresLeft = 2;
    screen.show({"37.4 cm", "n=10"});
    EXPECT_TRUE(screen.failing());
    EXPECT_TRUE(d.glass.empty());
    screen.retry(); // still failing
    EXPECT_TRUE(screen.failing());
    screen.retry();
    EXPECT_FALSE(screen.failing());
    EXPECT_EQ(d.glass[0], "37.4 cm");
    EXPECT_EQ(screen.errors(), 2u);
}

TEST(TheLcdScreen, OpensLaterWhenTheDisplayWasAbsentAtStart) {
    FlakyDisplay d;
    d.failuresLeft = 1;
    LcdScreen screen(d);
    EXPECT_FALSE(screen.open());
    screen.show({"Ready"});
    EXPECT_EQ(d.opens, 2);
    EXPECT_EQ(d.glass[0], "Ready");
}

} // namespace
} // namespace rangefinder::daemon
