// SPDX-License-Identifier: Apache-2.0
// Tests of the settings file: defaults, values, and a file:line message for every mistake.
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include "app/config/config.h"
#include "app/config/profile.h"
#include "tests/unit/support/temp_dir.h"

namespace rangefinder::config {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

std::string errorOf(const std::string& text) {
    auto c = parse(text, "rf.toml");
    return c ? std::string("(no error)") : c.error();
}

TEST(AnEmptyFile, GivesTheThesisDefaults) {
    auto c = parse("", "rf.toml");
    ASSERT_TRUE(c) << c.error();
    EXPECT_EQ(c->vision.red.satMin, 131);
    EXPECT_EQ(c->vision.erodeIterations, 3);
    EXPECT_EQ(c->ranging.span.minCm, 25);
    EXPECT_EQ(c->ranging.cubic[3], -0.94447);
    EXPECT_EQ(c->appliance.pairsPerReading, 10u);
    EXPECT_EQ(c->appliance.layout.columns, 16);
}

TEST(ASettingsFile, SetsWhatItNames) {
    auto c = parse(R"(
[vision]
sat_min = 120
min_roundness = 0.8
[ranging]
cubic = [100000, -6000, 120, -0.9]
span_max_cm = 60
[measure]
capture = "after_press"
pairs_per_reading = 5
long_press_ms = 800
[display]
units = "in"
columns = 20
rows = 4
[log]
levels = "warn,Camera=debug"
)",
                   "rf.toml");
    ASSERT_TRUE(c) << c.error();
    EXPECT_EQ(c->vision.red.satMin, 120);
    EXPECT_EQ(c->vision.minRoundness, 0.8);
    EXPECT_EQ(c->ranging.cubic[0], 100000);
    EXPECT_EQ(c->ranging.span.maxCm, 60);
    EXPECT_EQ(c->appliance.capture, appliance::Capture::AfterPress);
    EXPECT_EQ(c->appliance.pairsPerReading, 5u);
    EXPECT_EQ(c->appliance.gestures.longPress, std::chrono::milliseconds(800));
    EXPECT_EQ(c->appliance.units, ui::Units::Inches);
    EXPECT_EQ(c->appliance.layout.rows, 4);
    EXPECT_EQ(c->log.levels, "warn,Camera=debug");
    EXPECT_THAT(c->text, HasSubstr("sat_min = 120"));
}

TEST(AnUnknownKey, IsNamedWithItsLineAndTheNearestKnownKey) {
    EXPECT_EQ(errorOf("[vision]\n\nsat_mn = 3\n"),
              "rf.toml:3: vision.sat_mn: unknown key (did you mean vision.sat_min?)");
}

TEST(AnUnknownSection, IsNamed) {
    EXPECT_THAT(errorOf("[visoin]\nsat_min = 3\n"),
                StartsWith("rf.toml:1: visoin: unknown section (did you mean vision?)"));
}

TEST(AWrongType, IsNamedWithItsLine) {
    EXPECT_EQ(errorOf("[vision]\nsat_min = \"high\"\n"),
              "rf.toml:2: vision.sat_min: expected an integer (0..255)");
    EXPECT_THAT(errorOf("[measure]\nrecord = 1\n"),
                StartsWith("rf.toml:2: measure.record: expected true or false"));
    EXPECT_THAT(errorOf("[ranging]\ncubic = [1, 2]\n"),
                StartsWith("rf.toml:2: ranging.cubic: expected an array of 4 numbers"));
    EXPECT_THAT(errorOf("vision = 3\n"), StartsWith("rf.toml:1: vision: expected a table"));
}

TEST(AValueOutOfRange, IsNamedWithItsLine) {
    EXPECT_EQ(errorOf("[vision]\nsat_min = 300\n"),
              "rf.toml:2: vision.sat_min: 300 is outside (0..255)");
    EXPECT_THAT(errorOf("[vision]\nmin_roundness = 1.5\n"),
                StartsWith("rf.toml:2: vision.min_roundness: 1.5 is outside"));
}

TEST(TheConsistencyThreshold, IsASettingCheckedLikeTheOthers) {
    EXPECT_EQ(parse("", "rf.toml")->ranging.consistencySigma, ranging::kDefaultConsistencySigma);
    EXPECT_EQ(parse("[ranging]\nconsistency_sigma = 5\n", "rf.toml")->ranging.consistencySigma, 5);
    EXPECT_EQ(errorOf("[ranging]\nconsistency_sigma = 0\n"),
              "rf.toml:2: ranging.consistency_sigma: 0.0 is outside (0.5..100)");
    EXPECT_THAT(errorOf("[ranging]\nconsistency_sigma = \"3\"\n"),
                StartsWith("rf.toml:2: ranging.consistency_sigma: expected a number"));
}

// The model a settings file makes tests its cameras by the file's threshold.
TEST(TheConsistencyThreshold, ReachesTheModel) {
    auto strict = parse("[ranging]\nconsistency_sigma = 3\n", "rf.toml");
    auto loose = parse("[ranging]\nconsistency_sigma = 100\n", "rf.toml");
    ASSERT_TRUE(strict && loose);
    vision::Blob left, right;
    left.area = 11600;
    right.area = 11600 * 1.21; // issue 14's damaged frame
    EXPECT_FALSE(makeModel(*strict).value()->estimate(left, right).consistent);
    EXPECT_TRUE(makeModel(*loose).value()->estimate(left, right).consistent);
}

TEST(TheMqttSection, IsOffByDefaultAndReadsItsKeys) {
    EXPECT_FALSE(parse("", "rf.toml")->mqtt.enabled);
    auto c = parse("[mqtt]\nenabled = true\nhost = \"broker.lan\"\nport = 8883\n"
                   "device = \"bench-2\"\nca_file = \"/etc/ssl/ca.pem\"\nrate = 5\n",
                   "rf.toml");
    ASSERT_TRUE(c) << c.error();
    EXPECT_TRUE(c->mqtt.enabled);
    EXPECT_EQ(c->mqtt.host, "broker.lan");
    EXPECT_EQ(c->mqtt.port, 8883);
    EXPECT_EQ(c->mqtt.device, "bench-2");
    EXPECT_EQ(c->mqtt.caFile, "/etc/ssl/ca.pem");
    EXPECT_EQ(c->mqtt.rate, 5);
    EXPECT_EQ(c->mqtt.topicPrefix, "rangefinder");
}

TEST(TheMqttSection, RefusesWhatCannotWork) {
    EXPECT_EQ(errorOf("[mqtt]\nenabled = true\n"),
              "rf.toml:2: mqtt.enabled: needs mqtt.host or mqtt.socket");
    EXPECT_THAT(errorOf("[mqtt]\ndevice = \"a/b\"\n"),
                StartsWith("rf.toml:2: mqtt.device: \"a/b\" may hold only letters"));
    EXPECT_THAT(errorOf("[mqtt]\ntopic_prefix = \"site/#\"\n"),
                StartsWith("rf.toml:2: mqtt.topic_prefix: must not hold the wildcards"));
    EXPECT_THAT(errorOf("[mqtt]\nhost = \"h\"\nsocket = \"/run/m.sock\"\n"),
                StartsWith("rf.toml:3: mqtt.socket: give mqtt.host or mqtt.socket"));
    EXPECT_THAT(errorOf("[mqtt]\ncert_file = \"c.pem\"\n"),
                StartsWith("rf.toml:2: mqtt.cert_file: a client certificate needs both"));
    EXPECT_THAT(errorOf("[mqtt]\npassword = \"secret\"\n"),
                StartsWith("rf.toml:2: mqtt.password: unknown key"));
}

TEST(AnUnknownWord, ListsTheWordsThatWork) {
    EXPECT_EQ(errorOf("[display]\nunits = \"feet\"\n"),
              "rf.toml:2: display.units: \"feet\" is not one of \"cm\", \"in\"");
}

TEST(SettingsThatContradictEachOther, AreNamedAtTheLineOfTheFirst) {
    EXPECT_THAT(errorOf("[vision]\nval_min = 240\n"), StartsWith("rf.toml:2: vision.val_min:"));
    EXPECT_THAT(errorOf("[ranging]\nspan_min_cm = 60\n"),
                StartsWith("rf.toml:2: ranging.span_min_cm: must be less"));
    EXPECT_THAT(errorOf("[vision]\nerode_kernel_size = 4\n"), HasSubstr("must be odd"));
    EXPECT_THAT(errorOf("[log]\nlevels = \"loud\"\n"), StartsWith("rf.toml:2: log.levels:"));
}

TEST(ALogLevelSpec, NamingACategoryThatDoesNotExistIsRefusedWithTheCategories) {
    EXPECT_EQ(errorOf("[log]\nlevels = \"info,Camra=debug\"\n"),
              "rf.toml:2: log.levels: \"info,Camra=debug\" names the unknown category \"Camra\" "
              "(Camera, Button, Lcd, Ranging, Appliance, History, Telemetry)");
    EXPECT_EQ(errorOf("[log]\nlevels = \"warn,Ranging=debug,Lcd=trace\"\n"), "(no error)");
}

TEST(ATomlSyntaxError, IsNamedWithItsLine) {
    EXPECT_THAT(errorOf("[vision]\nsat_min = = 3\n"), StartsWith("rf.toml:2: "));
}

TEST(AMissingFile, IsNamed) {
    auto c = load("/nonexistent/rangefinder.toml");
    ASSERT_FALSE(c);
    EXPECT_THAT(c.error(), StartsWith("/nonexistent/rangefinder.toml: cannot open"));
}

std::string dotted(std::size_t parts) {
    std::string key = "a";
    for (std::size_t i = 1; i < parts; ++i)
        key += ".a";
    return key;
}

// Issue 14, defect 2: a key 40000 parts deep overflowed toml++'s stack (SIGSEGV, exit 139).
TEST(ADeeplyDottedKey, IsRefusedWithItsLineBeforeParsing) {
    EXPECT_EQ(
        errorOf("# hostile\n[" + dotted(40000) + "]\n"),
        "rf.toml:2: a key nested more than 64 parts deep (no rangefinder key has more than 3)");
    EXPECT_THAT(errorOf("\n\n" + dotted(40000) + " = 1\n"), StartsWith("rf.toml:3: a key nested"));
    EXPECT_THAT(errorOf("x = { " + dotted(40000) + " = 1 }\n"),
                StartsWith("rf.toml:1: a key nested"));
}

TEST(ADeeplyDottedKey, IsNotConfusedWithDotsInStringsNumbersOrComments) {
    const std::string dots(200, '.');
    EXPECT_THAT(errorOf("[vision]\nsat_min = 3 # " + dots + "\n"), StartsWith("(no error)"));
    EXPECT_THAT(errorOf("[log]\nlevels = \"" + dots + "\"\n"), HasSubstr("log.levels"));
    EXPECT_THAT(errorOf("[log]\nlevels = \"\"\"\n" + dots + "\"\"\"\n"), HasSubstr("log.levels"));
    EXPECT_THAT(errorOf(dotted(64) + " = 1\n"), Not(HasSubstr("nested")));
}

TEST(ASettingsText, LargerThanAMebibyteIsRefused) {
    EXPECT_EQ(errorOf(std::string((1 << 20) + 1, '#')),
              "rf.toml:1: 1048577 bytes, more than a settings file or profile may have (1024 KiB)");
}

// Issue 14, defect 6: a folder as the settings file was read as empty settings.
TEST(ASettingsPath, ThatIsADirectoryIsRefused) {
    const test::TempDir dir;
    auto c = load(dir.path());
    ASSERT_FALSE(c);
    EXPECT_EQ(c.error(), dir.path().string() + ": is a directory");
}

// Issue 14, defect 5: a FIFO blocked the open for ever, /dev/zero read without end.
TEST(ASettingsPath, ThatIsAFifoOrADeviceIsRefusedWithoutOpeningIt) {
    const test::TempDir dir;
    const auto fifo = dir / "rf.toml";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    auto c = load(fifo);
    ASSERT_FALSE(c);
    EXPECT_EQ(c.error(), fifo.string() + ": is a FIFO, not a regular file");
    auto z = load("/dev/zero");
    ASSERT_FALSE(z);
    EXPECT_EQ(z.error(), "/dev/zero: is a device, not a regular file");
}

TEST(TheExample, ParsesToTheDefaults) {
    auto c = parse(example(), "example");
    ASSERT_TRUE(c) << c.error();
    const Config defaults;
    EXPECT_EQ(c->vision.red.valMax, defaults.vision.red.valMax);
    EXPECT_EQ(c->ranging.cubic, defaults.ranging.cubic);
    EXPECT_EQ(c->appliance.measureTimeout, defaults.appliance.measureTimeout);
}

TEST(TheExample, DocumentsEveryKey) {
    const std::string text = example();
    for (const char* key : {"hue_low_min", "sat_min", "erode_iterations", "min_roundness", "cubic",
                            "span_max_cm", "pairs_per_reading", "capture", "idle_timeout_s",
                            "units", "uncertainty", "path", "levels"})
        EXPECT_THAT(text, HasSubstr(std::string("\n") + key + " = ")) << key;
}

TEST(TheEffectiveSettings, ParseBackToTheSameValues) {
    auto c = parse("[vision]\nsat_min = 120\n[display]\nunits = \"in\"\n", "rf.toml");
    ASSERT_TRUE(c) << c.error();
    c->cameras.source = CameraSource::Replay; // an override made after reading the file
    c->cameras.dataset = "/data/x";
    auto back = parse(effective(*c), "effective");
    ASSERT_TRUE(back) << back.error();
    EXPECT_EQ(back->vision.red.satMin, 120);
    EXPECT_EQ(back->appliance.units, ui::Units::Inches);
    EXPECT_EQ(back->cameras.source, CameraSource::Replay);
    EXPECT_EQ(back->cameras.dataset, "/data/x");
}

TEST(TheInstalledConfigFile, IsExactlyTheGeneratedExample) {
    std::ifstream in(std::string(RANGEFINDER_SOURCE_DIR) + "/app/config/rangefinder.toml");
    ASSERT_TRUE(in);
    std::ostringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), example())
        << "regenerate: rangefinder config --example > app/config/rangefinder.toml";
}

} // namespace
} // namespace rangefinder::config
