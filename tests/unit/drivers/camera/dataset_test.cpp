// SPDX-License-Identifier: Apache-2.0
// Tests of the dataset format: CSV fields and the manifest's checks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "drivers/camera/dataset.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::drivers {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

TEST(ACsvLine, SplitsOnCommasAndKeepsQuotedOnes) {
    EXPECT_EQ(*splitCsvLine("a,b,c"), (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_EQ(*splitCsvLine(R"("x, y.png",b,)"), (std::vector<std::string>{"x, y.png", "b", ""}));
    EXPECT_EQ(*splitCsvLine(R"("say ""cheese""",1)"),
              (std::vector<std::string>{R"(say "cheese")", "1"}));
    EXPECT_EQ(*splitCsvLine("a,b\r"), (std::vector<std::string>{"a", "b"}));
    EXPECT_FALSE(splitCsvLine(R"("open,b)"));
}

TEST(AManifest, KeepsExtraColumnsAndSkipsBlankLines) {
    test::TempDir dir;
    dir.write("manifest.csv", "\xEF\xBB\xBFleft,right,actual_cm,seed\n"
                              "l.png,r.png,25,7\n"
                              "\n"
                              "\"a b.png\",r.png,,8\n");
    auto ds = readManifest(dir.path());
    ASSERT_TRUE(ds) << ds.error();
    ASSERT_EQ(ds->rows.size(), 2u);
    EXPECT_EQ(ds->rows[0].line, 2);
    EXPECT_EQ(*ds->rows[0].actualCm, 25);
    EXPECT_EQ(ds->rows[0].extra.at("seed"), "7");
    EXPECT_EQ(ds->rows[1].line, 4);
    EXPECT_EQ(ds->rows[1].left, "a b.png");
    EXPECT_FALSE(ds->rows[1].actualCm);
    EXPECT_EQ(ds->leftPath(ds->rows[1]), dir.path() / "a b.png");
}

TEST(AManifest, AcceptsColumnsInAnyOrderAndNoActualDistance) {
    test::TempDir dir;
    dir.write("manifest.csv", "right,left\nr.png,l.png\n");
    auto ds = readManifest(dir.path());
    ASSERT_TRUE(ds) << ds.error();
    EXPECT_EQ(ds->rows[0].left, "l.png");
    EXPECT_EQ(ds->rows[0].right, "r.png");
}

struct ManifestError {
    std::string text, message;
};

class ABadManifest : public ::testing::TestWithParam<ManifestError> {};

TEST_P(ABadManifest, IsRefusedWithItsLine) {
    test::TempDir dir;
    dir.write("manifest.csv", GetParam().text);
    auto ds = readManifest(dir.path());
    ASSERT_FALSE(ds);
    EXPECT_THAT(ds.error(), StartsWith((dir.path() / "manifest.csv").string() + ":"));
    EXPECT_THAT(ds.error(), HasSubstr(GetParam().message));
}

INSTANTIATE_TEST_SUITE_P(
    Errors, ABadManifest,
    ::testing::Values(ManifestError{"", ":1: empty manifest"},
                      ManifestError{"left,actual_cm\n", ":1: missing column 'right'"},
                      ManifestError{"right\n", ":1: missing column 'left'"},
                      ManifestError{"left,right,actual_cm\na,b,x1\n", ":2: actual_cm 'x1'"},
                      ManifestError{"left,right,actual_cm\na,b,-3\n", ":2: actual_cm '-3' must"},
                      ManifestError{"left,right,actual_cm\na,b,nan\n", ":2: actual_cm 'nan'"},
                      ManifestError{"left,right\na,b\na\n", ":3: expected 2 fields, found 1"},
                      ManifestError{"left,right\n,b\n", ":2: empty 'left' path"},
                      ManifestError{"left,right\n\"a,b\n", ":2: unterminated quote"}));

TEST(AMissingDatasetFolder, IsNamed) {
    auto ds = readManifest("/nonexistent/dataset");
    ASSERT_FALSE(ds);
    EXPECT_THAT(ds.error(), HasSubstr("/nonexistent/dataset"));
}

} // namespace
} // namespace rangefinder::drivers
