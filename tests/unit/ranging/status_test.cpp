// SPDX-License-Identifier: Apache-2.0
// Tests of the status words and how failures of the two sides are combined.
#include <gtest/gtest.h>

#include "app/ranging/status.h"

namespace rangefinder::ranging {
namespace {

TEST(EveryStatus, RoundTripsThroughItsWord) {
    for (const Status s :
         {Status::Ok, Status::NoTarget, Status::TargetCutOff, Status::NotRound, Status::OutOfRange,
          Status::Inconsistent, Status::TooTilted, Status::CameraMissing, Status::BadInput}) {
        ASSERT_TRUE(statusFromString(toString(s)));
        EXPECT_EQ(*statusFromString(toString(s)), s);
    }
    EXPECT_FALSE(statusFromString("fine"));
}

TEST(TheStatusWords, AreTheContracts) {
    EXPECT_EQ(toString(Status::OutOfRange), "out_of_range");
    EXPECT_EQ(toString(Status::CameraMissing), "camera_missing");
    EXPECT_EQ(toString(Status::BadInput), "bad_input");
    EXPECT_EQ(toString(Status::Inconsistent), "inconsistent");
    EXPECT_EQ(toString(Status::TooTilted), "too_tilted");
}

TEST(WithheldPairs, AreTheMeasuredOnesAReadingDoesNotCount) {
    EXPECT_TRUE(withheld(Status::Inconsistent));
    EXPECT_TRUE(withheld(Status::TooTilted));
    EXPECT_FALSE(withheld(Status::Ok));
    EXPECT_FALSE(withheld(Status::OutOfRange));
}

TEST(OfTwoFailures, TheMoreInformativeWins) {
    EXPECT_EQ(moreInformative(Status::NoTarget, Status::TargetCutOff), Status::TargetCutOff);
    EXPECT_EQ(moreInformative(Status::NotRound, Status::NoTarget), Status::NotRound);
    EXPECT_EQ(moreInformative(Status::Ok, Status::NoTarget), Status::NoTarget);
    EXPECT_EQ(moreInformative(Status::TargetCutOff, Status::CameraMissing), Status::CameraMissing);
    // A pair the cameras disagree on is nearer a reading than no target, but out of range is
    // only a matter of where the user stands.
    EXPECT_EQ(moreInformative(Status::OutOfRange, Status::Inconsistent), Status::Inconsistent);
    EXPECT_EQ(moreInformative(Status::Inconsistent, Status::NoTarget), Status::NoTarget);
    // A disc turned too far is nearer a reading than one the methods disagree on.
    EXPECT_EQ(moreInformative(Status::Inconsistent, Status::TooTilted), Status::TooTilted);
    EXPECT_EQ(moreInformative(Status::TooTilted, Status::NoTarget), Status::NoTarget);
}

} // namespace
} // namespace rangefinder::ranging
