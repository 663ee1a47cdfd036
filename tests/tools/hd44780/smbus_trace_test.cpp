// SPDX-License-Identifier: Apache-2.0
// Tests of the smbus_write trace-line parser the decoder reads the kernel rig's bus with.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/tools/hd44780/smbus_trace.h"

namespace rangefinder::tools {
namespace {

using namespace std::chrono_literals;
using testing::ElementsAre;

TEST(AnSmbusTraceLine, GivesTheSendByteOfAFullTracerLineWithItsTime) {
    const auto w =
        parseSmbusWrite("    rangefinderd-93      [000] .....    12.345678: smbus_write: "
                        "i2c-0 a=027 f=0000 c=48 BYTE l=0 []");
    ASSERT_TRUE(w);
    EXPECT_EQ(w->adapter, 0);
    EXPECT_EQ(w->address, 0x27);
    EXPECT_THAT(w->bytes, ElementsAre(0x48));
    ASSERT_TRUE(w->time);
    EXPECT_EQ(*w->time, 12s + 345678us);
}

TEST(AnSmbusTraceLine, ParsesTheEventPartAloneWithoutATime) {
    const auto w = parseSmbusWrite("smbus_write: i2c-1 a=03f f=0000 c=c BYTE l=0 []");
    ASSERT_TRUE(w);
    EXPECT_EQ(w->adapter, 1);
    EXPECT_EQ(w->address, 0x3F);
    EXPECT_THAT(w->bytes, ElementsAre(0x0C));
    EXPECT_FALSE(w->time);
}

TEST(AnSmbusTraceLine, SendsTheCommandThenTheListedBytesOfDataWrites) {
    const auto byteData =
        parseSmbusWrite("smbus_write: i2c-0 a=027 f=0000 c=48 BYTE_DATA l=1 [4c]");
    ASSERT_TRUE(byteData);
    EXPECT_THAT(byteData->bytes, ElementsAre(0x48, 0x4C));
    const auto block =
        parseSmbusWrite("smbus_write: i2c-0 a=027 f=0000 c=48 I2C_BLOCK_DATA l=3 [02-4c-48]");
    ASSERT_TRUE(block);
    EXPECT_THAT(block->bytes, ElementsAre(0x48, 0x4C, 0x48));
}

TEST(AnSmbusTraceLine, IgnoresOtherLinesAndMalformedOnes) {
    EXPECT_FALSE(parseSmbusWrite("smbus_read: i2c-0 a=027 f=0000 c=0 BYTE"));
    EXPECT_FALSE(parseSmbusWrite("smbus_write: i2c-0 a=027 f=0000 c=0 QUICK l=0 []"));
    EXPECT_FALSE(parseSmbusWrite("smbus_write: i2c-0 a=027 f=0000 c=1ff BYTE l=0 []"));
    EXPECT_FALSE(parseSmbusWrite("smbus_write: i2c-0 a=zz f=0000 c=1 BYTE l=0 []"));
    EXPECT_FALSE(parseSmbusWrite("smbus_write: i2c-0 a=027 f=0000 c=1 BYTE_DATA l=2 [01]"));
    EXPECT_FALSE(parseSmbusWrite("# tracer: nop"));
}

} // namespace
} // namespace rangefinder::tools
