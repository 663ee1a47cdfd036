// SPDX-License-Identifier: Apache-2.0
// Tests of `rangefinder history`: table, JSON Lines and CSV, --since and --limit, bad input,
// a missing or corrupt database, and reading beside a writer.
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/history/history.h"
#include "app/history/timestamp.h"
#include "tests/unit/cli/run_cli.h"
#include "tests/unit/history/sample_record.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::cli {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr std::int64_t kMinute = 60 * 1000;

history::HistoryRecord reading(std::int64_t unixMs, double distance) {
    return history::test::sampleRecord(unixMs, distance);
}

class HistoryCommand : public ::testing::Test {
protected:
    // Stores readings `minutesAgo` minutes before now, in that order.
    void store(const std::vector<int>& minutesAgo) {
        auto h = history::History::open(db_);
        ASSERT_TRUE(h) << h.error().message;
        double distance = 30.0;
        for (int m : minutesAgo)
            ASSERT_TRUE(h->append(reading(now_ - m * kMinute, distance++)));
    }
    Outcome history(std::vector<std::string> args) {
        args.insert(args.begin(), {"history", "--db", db_.string()});
        return rangefinder(args);
    }

    test::TempDir dir_;
    std::filesystem::path db_ = dir_ / "history.db";
    std::int64_t now_ = history::nowUnixMs();
};

TEST_F(HistoryCommand, PrintsATableNewestFirst) {
    store({30, 20, 10});
    const Outcome r = history({});
    EXPECT_EQ(r.code, kMeasured);
    EXPECT_EQ(r.err, "");
    const auto rows = splitLines(r.out);
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_THAT(rows[0], HasSubstr("distance"));
    EXPECT_THAT(rows[1], StartsWith("     3  "));
    EXPECT_THAT(rows[1], HasSubstr("32.00 cm"));
    EXPECT_THAT(rows[1], HasSubstr("9/10"));
    EXPECT_THAT(rows[3], StartsWith("     1  "));
    EXPECT_THAT(rows[3], HasSubstr(history::formatUtc(now_ - 30 * kMinute)));
}

TEST_F(HistoryCommand, PrintsOneJsonObjectPerReadingWithEveryField) {
    store({5});
    const Outcome r = history({"--json"});
    EXPECT_EQ(r.code, kMeasured);
    const auto objects = jsonLines(r.out);
    ASSERT_EQ(objects.size(), 1u);
    const auto& j = objects[0];
    EXPECT_THAT(j.dump(), StartsWith(R"({"id":1,"time":")"));
    EXPECT_EQ(j["unix_ms"], now_ - 5 * kMinute);
    EXPECT_EQ(j["time"], history::formatUtc(now_ - 5 * kMinute));
    EXPECT_EQ(j["status"], "ok");
    EXPECT_EQ(j["distance_cm"], 30.0);
    EXPECT_EQ(j["stddev_cm"], 0.4);
    EXPECT_EQ(j["stderr_cm"], 0.125);
    EXPECT_EQ(j["pairs"], 10);
    EXPECT_EQ(j["measured"], 9);
    EXPECT_EQ(j["left"]["area"], 13466.0);
    EXPECT_EQ(j["left"]["cx"], 320.5);
    EXPECT_EQ(j["right"]["cy"], 241.0);
    EXPECT_EQ(j["model"], "area_cubic");
    EXPECT_EQ(j["latency_ms"], 42.5);
    EXPECT_EQ(j["skew_ms"], 3.25);
    EXPECT_EQ(j["config_sha256"].get<std::string>().size(), 64u);
    EXPECT_EQ(j["sent"], false);
    EXPECT_TRUE(j["sent_unix_ms"].is_null());
}

TEST_F(HistoryCommand, ShowsWhichReadingsTheBrokerHas) {
    store({3, 2, 1});
    {
        auto h = history::History::open(db_);
        ASSERT_TRUE(h);
        ASSERT_EQ(h->markPublished({2}, now_), 1);
    }
    const auto objects = jsonLines(history({"--json"}).out);
    ASSERT_EQ(objects.size(), 3u);
    EXPECT_EQ(objects[1]["id"], 2);
    EXPECT_EQ(objects[1]["sent"], true);
    EXPECT_EQ(objects[1]["sent_unix_ms"], now_);
    EXPECT_EQ(objects[0]["sent"], false);
    const auto rows = splitLines(history({}).out);
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_THAT(rows[0], ::testing::EndsWith("sent"));
    EXPECT_THAT(rows[1], ::testing::EndsWith("  no"));
    EXPECT_THAT(rows[2], ::testing::EndsWith("  yes"));
    const auto csv = splitLines(history({"--csv"}).out);
    // sent_unix_ms, then the consistency columns (empty: no camera distances, none dropped)
    // and the tilt (empty: none seen).
    EXPECT_THAT(csv[2], ::testing::EndsWith("," + std::to_string(now_) + ",,,,"));
    EXPECT_THAT(csv[1], ::testing::EndsWith(",,,,,"));
}

TEST_F(HistoryCommand, WritesNullsAsJsonNullAndEmptyCsvFields) {
    {
        auto h = history::History::open(db_);
        ASSERT_TRUE(h);
        history::HistoryRecord r = reading(now_, 0);
        r.status = "no_target";
        r.distanceCm.reset();
        r.measured = 0;
        r.left = {};
        r.model = "area_cubic, v2"; // a comma: the CSV field must be quoted
        ASSERT_TRUE(h->append(r));
    }
    const auto j = jsonLines(history({"--json"}).out).at(0);
    EXPECT_TRUE(j["distance_cm"].is_null());
    EXPECT_TRUE(j["left"]["area"].is_null());
    const auto csv = splitLines(history({"--csv"}).out);
    ASSERT_EQ(csv.size(), 2u);
    EXPECT_THAT(csv[1], HasSubstr(",no_target,,0.4,"));
    EXPECT_THAT(csv[1], HasSubstr(",10,0,,,,13380.5,"));
    EXPECT_THAT(csv[1], HasSubstr(",\"area_cubic, v2\","));
}

TEST_F(HistoryCommand, WritesCsvWithAHeader) {
    store({2, 1});
    const Outcome r = history({"--csv"});
    EXPECT_EQ(r.code, kMeasured);
    const auto rows = splitLines(r.out);
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[0], "id,time,unix_ms,status,distance_cm,stddev_cm,stderr_cm,pairs,measured,"
                       "left_area,left_cx,left_cy,right_area,right_cx,right_cy,model,latency_ms,"
                       "skew_ms,config_sha256,sent_unix_ms,left_distance_cm,right_distance_cm,"
                       "dropped,tilt_deg");
    EXPECT_THAT(rows[1], StartsWith("2," + history::formatUtc(now_ - kMinute) + "," +
                                    std::to_string(now_ - kMinute) +
                                    ",ok,31,0.4,0.125,10,9,13466,320.5,240.25,13380.5,301,241,"
                                    "area_cubic,42.5,3.25,"));
}

TEST_F(HistoryCommand, KeepsReadingsSinceARelativeOrAbsoluteTime) {
    store({120, 45, 30, 1});
    EXPECT_EQ(jsonLines(history({"--json", "--since", "1h"}).out).size(), 3u);
    EXPECT_EQ(jsonLines(history({"--json", "--since", "40m"}).out).size(), 2u);
    const std::string at = history::formatUtc(now_ - 35 * kMinute);
    const auto since = jsonLines(history({"--json", "--since", at}).out);
    ASSERT_EQ(since.size(), 2u);
    EXPECT_EQ(since[0]["id"], 4);
    EXPECT_EQ(since[1]["id"], 3);
    EXPECT_EQ(jsonLines(history({"--json", "--since", "2000-01-01"}).out).size(), 4u);
}

TEST_F(HistoryCommand, StopsAtTheLimitAndShowsTwentyInTheTableByDefault) {
    store(std::vector<int>(25, 3));
    EXPECT_EQ(jsonLines(history({"--json", "--limit", "2"}).out).size(), 2u);
    EXPECT_EQ(jsonLines(history({"--json"}).out).size(), 25u);
    EXPECT_EQ(splitLines(history({}).out).size(), 21u);
    EXPECT_EQ(splitLines(history({"--limit", "25"}).out).size(), 26u);
}

TEST_F(HistoryCommand, SaysSoWhenThereAreNoReadings) {
    store({});
    const Outcome r = history({"--since", "1h"});
    EXPECT_EQ(r.code, kMeasured);
    EXPECT_THAT(r.out, StartsWith("no readings since "));
    EXPECT_EQ(history({"--json"}).out, "");
    EXPECT_EQ(splitLines(history({"--csv"}).out).size(), 1u);
}

TEST_F(HistoryCommand, RefusesABadSinceOrLimitWithExitTwo) {
    store({1});
    for (const std::vector<std::string>& bad : {std::vector<std::string>{"--since", "yesterday"},
                                                {"--since", "2026-02-30"},
                                                {"--limit", "0"},
                                                {"--limit", "-3"},
                                                {"--limit", "ten"},
                                                {"--limit", "5x"}}) {
        const Outcome r = history(bad);
        EXPECT_EQ(r.code, kBadInput) << bad[1];
        EXPECT_EQ(r.out, "") << bad[1];
        EXPECT_THAT(r.err, HasSubstr(bad[0])) << bad[1];
        EXPECT_THAT(r.err, HasSubstr("'" + bad[1] + "'"));
    }
}

TEST_F(HistoryCommand, RefusesJsonAndCsvTogether) {
    EXPECT_EQ(history({"--json", "--csv"}).code, kBadInput);
}

TEST_F(HistoryCommand, NamesAMissingDatabaseAndExitsTwo) {
    const Outcome r = history({});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_THAT(r.err, HasSubstr(db_.string()));
    EXPECT_THAT(r.err, HasSubstr("no such file"));
    EXPECT_FALSE(std::filesystem::exists(db_));
}

TEST_F(HistoryCommand, NamesACorruptDatabaseAndExitsTwo) {
    dir_.write("history.db", std::string(5000, 'x'));
    const Outcome r = history({});
    EXPECT_EQ(r.code, kBadInput);
    EXPECT_THAT(r.err, HasSubstr(db_.string()));
    EXPECT_THAT(r.err, HasSubstr("not an SQLite database"));
}

TEST_F(HistoryCommand, FindsTheDatabaseThroughTheSettingsFile) {
    store({1, 2});
    const auto settings =
        dir_.write("rangefinder.toml", "[history]\npath = \"" + db_.string() + "\"\n");
    const Outcome r = rangefinder({"history", "--config", settings.string(), "--json"});
    EXPECT_EQ(r.code, kMeasured) << r.err;
    EXPECT_EQ(jsonLines(r.out).size(), 2u);
}

TEST_F(HistoryCommand, PrefersDbToTheSettingsFile) {
    store({1});
    const auto settings =
        dir_.write("rangefinder.toml", "[history]\npath = \"/nonexistent/history.db\"\n");
    const Outcome r = history({"--config", settings.string(), "--json"});
    EXPECT_EQ(r.code, kMeasured) << r.err;
    EXPECT_EQ(jsonLines(r.out).size(), 1u);
}

TEST_F(HistoryCommand, RefusesABadSettingsFileWithExit78) {
    const auto settings = dir_.write("rangefinder.toml", "[history]\npaht = \"x\"\n");
    const Outcome r = rangefinder({"history", "--config", settings.string()});
    EXPECT_EQ(r.code, kBadConfig);
    EXPECT_THAT(r.err, HasSubstr(settings.string() + ":2"));
}

TEST_F(HistoryCommand, ReadsWhileTheDaemonHoldsTheDatabaseOpen) {
    auto writer = history::History::open(db_);
    ASSERT_TRUE(writer);
    ASSERT_TRUE(writer->append(reading(now_, 33.0)));
    EXPECT_EQ(jsonLines(history({"--json"}).out).size(), 1u);
    ASSERT_TRUE(writer->append(reading(now_ + 1, 34.0)));
    const auto after = jsonLines(history({"--json"}).out);
    ASSERT_EQ(after.size(), 2u);
    EXPECT_EQ(after[0]["distance_cm"], 34.0);
}

} // namespace
} // namespace rangefinder::cli
