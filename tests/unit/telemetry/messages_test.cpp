// SPDX-License-Identifier: Apache-2.0
// Tests of the topics, the reading payload (the history row) and Home Assistant's discovery.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/history/history_json.h"
#include "app/telemetry/messages.h"
#include "tests/unit/history/sample_record.h"

namespace rangefinder::telemetry {
namespace {

using Json = nlohmann::json;

TEST(TheTopics, AreUnderThePrefixAndTheDevice) {
    MqttSettings s;
    s.topicPrefix = "site/rf";
    const Topics t = topicsFor(s, "bench-1");
    EXPECT_EQ(t.reading, "site/rf/bench-1/reading");
    EXPECT_EQ(t.status, "site/rf/bench-1/status");
    EXPECT_EQ(t.discovery, "homeassistant/sensor/bench-1_distance/config");
}

TEST(ADeviceName, MustBeOneSafeTopicLevel) {
    EXPECT_EQ(badDevice("rf-3f2a9c1b0d4e"), "");
    EXPECT_NE(badDevice(""), "");
    EXPECT_NE(badDevice("a/b"), "");
    EXPECT_NE(badDevice("a+"), "");
    EXPECT_NE(badDevice(std::string(65, 'a')), "");
}

TEST(ATopicPrefix, HasNoWildcardsOrEmptyLevels) {
    EXPECT_EQ(badPrefix("rangefinder"), "");
    EXPECT_EQ(badPrefix("site/floor2"), "");
    EXPECT_NE(badPrefix(""), "");
    EXPECT_NE(badPrefix("a/#"), "");
    EXPECT_NE(badPrefix("/a"), "");
    EXPECT_NE(badPrefix("a//b"), "");
}

TEST(AReadingPayload, IsTheHistoryRowWithTheDeviceAndAStableId) {
    history::HistoryEntry e;
    e.id = 42;
    e.timeUtc = "2026-12-14T10:00:00.000Z";
    e.configSha256 = std::string(64, 'a');
    e.record = history::test::sampleRecord(1797242400000);
    e.publishedUnixMs = 1797242400500; // not part of the row
    const Json j = Json::parse(readingPayload(e, "rf-1"));
    EXPECT_EQ(j["device"], "rf-1");
    EXPECT_EQ(j["uid"], "rf-1:42");
    Json row = j;
    row.erase("device");
    row.erase("uid");
    EXPECT_EQ(row, Json::parse(history::entryJson(e).dump()));
    EXPECT_EQ(j["distance_cm"], 32.58);
    EXPECT_FALSE(j.contains("sent"));
}

TEST(AnInconsistentReadingsPayload, CarriesTheWordAndEachCamerasDistance) {
    history::HistoryEntry e;
    e.id = 7;
    e.record = history::test::sampleRecord(1797242400000);
    e.record.status = "inconsistent";
    e.record.distanceCm.reset();
    e.record.left.distanceCm = 35.01;
    e.record.right.distanceCm = 31.87;
    const Json j = Json::parse(readingPayload(e, "rf-1"));
    EXPECT_EQ(j["status"], "inconsistent");
    EXPECT_TRUE(j["distance_cm"].is_null());
    EXPECT_EQ(j["left"]["distance_cm"], 35.01);
    EXPECT_EQ(j["right"]["distance_cm"], 31.87);
}

TEST(TheDiscoveryConfig, DescribesADistanceSensorWithItsAvailability) {
    const Topics t = topicsFor(MqttSettings{}, "rf-1");
    const Json j = Json::parse(discoveryPayload(t, "rf-1", "1.2.3"));
    EXPECT_EQ(j["unique_id"], "rf-1_distance");
    EXPECT_EQ(j["device_class"], "distance");
    EXPECT_EQ(j["unit_of_measurement"], "cm");
    EXPECT_EQ(j["state_class"], "measurement");
    EXPECT_EQ(j["state_topic"], "rangefinder/rf-1/reading");
    EXPECT_EQ(j["value_template"], "{{ value_json.distance_cm }}");
    EXPECT_EQ(j["availability_topic"], "rangefinder/rf-1/status");
    EXPECT_EQ(j["payload_available"], "online");
    EXPECT_EQ(j["payload_not_available"], "offline");
    EXPECT_EQ(j["device"]["identifiers"][0], "rf-1");
    EXPECT_EQ(j["device"]["sw_version"], "1.2.3");
}

} // namespace
} // namespace rangefinder::telemetry
