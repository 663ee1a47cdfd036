// SPDX-License-Identifier: Apache-2.0
// Tests of the config key: SHA-256 against the FIPS 180-2 test vectors.
#include <gtest/gtest.h>

#include "app/history/sha256.h"

namespace rangefinder::history {
namespace {

TEST(Sha256Hex, MatchesTheStandardsVectors) {
    EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256Hex, TellsTextsApartThatDifferInOneCharacter) {
    EXPECT_NE(sha256Hex("baseline_mm = 80\n"), sha256Hex("baseline_mm = 81\n"));
}

} // namespace
} // namespace rangefinder::history
