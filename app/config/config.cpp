// SPDX-License-Identifier: Apache-2.0
// Loading the TOML settings against the schema, and writing the documented example.
#include "app/config/config.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "app/config/schema.h"
#include "app/config/toml_reader.h"
#include "app/telemetry/settings.h"
#include "base/core/errno_text.h"
#include "base/core/regular_file.h"
#include "base/log/log.h"

namespace rangefinder::config {
namespace {

std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}

class Loader final : public Binder {
public:
    Loader(const toml::table& root, TomlReader& reader) : root_(root), reader_(reader) {}

    void section(const std::string& name, const std::string&) override {
        section_ = name;
        sections_.insert(name);
        current_ = nullptr;
        if (const toml::node* node = root_.get(name)) {
            current_ = node->as_table();
            if (!current_)
                fail(*node, name, "expected a table [" + name + "]");
        }
    }

    void integer(const std::string& key, int& field, long lo, long hi,
                 const std::string&) override {
        const toml::node* node = find(key);
        if (!node)
            return;
        if (!node->is_integer())
            return fail(*node, full(key), "expected an integer " + range(lo, hi));
        const auto value = node->as_integer()->get();
        if (value < lo || value > hi)
            return fail(*node, full(key), std::to_string(value) + " is outside " + range(lo, hi));
        field = static_cast<int>(value);
    }

    void number(const std::string& key, double& field, double lo, double hi,
                const std::string&) override {
        const toml::node* node = find(key);
        if (!node)
            return;
        const auto value = TomlReader::number(*node);
        if (!value)
            return fail(*node, full(key), "expected a number " + range(lo, hi));
        if (!(*value >= lo && *value <= hi))
            return fail(*node, full(key), formatNumber(*value) + " is outside " + range(lo, hi));
        field = *value;
    }

    void boolean(const std::string& key, bool& field, const std::string&) override {
        const toml::node* node = find(key);
        if (!node)
            return;
        if (!node->is_boolean())
            return fail(*node, full(key), "expected true or false");
        field = node->as_boolean()->get();
    }

    void text(const std::string& key, std::string& field, const std::string&) override {
        if (const toml::node* node = find(key))
            field = reader_.text(*node, full(key)).value_or(field);
    }

    void numbers(const std::string& key, std::vector<double*> fields, const std::string&) override {
        const toml::node* node = find(key);
        if (!node)
            return;
        if (const auto values = reader_.numbers(*node, full(key), fields.size()))
            for (std::size_t i = 0; i < fields.size(); ++i)
                *fields[i] = (*values)[i];
    }

    void integers(const std::string& key, std::array<int, 8>& fields, long lo, long hi,
                  const std::string&) override {
        const toml::node* node = find(key);
        if (!node)
            return;
        const toml::array* array = node->as_array();
        const std::string want =
            "expected an array of " + std::to_string(fields.size()) + " integers " + range(lo, hi);
        if (!array || array->size() != fields.size())
            return fail(*node, full(key), want);
        std::array<int, 8> values{};
        for (std::size_t i = 0; i < fields.size(); ++i) {
            const toml::node& item = (*array)[i];
            if (!item.is_integer() || item.as_integer()->get() < lo ||
                item.as_integer()->get() > hi)
                return fail(*node, full(key), want);
            values[i] = static_cast<int>(item.as_integer()->get());
        }
        fields = values;
    }

    void choice(const std::string& key, int& index, const std::vector<std::string>& words,
                const std::string&) override {
        const toml::node* node = find(key);
        if (!node)
            return;
        std::string list;
        for (const auto& w : words)
            list += (list.empty() ? "\"" : ", \"") + w + "\"";
        const auto value = node->value<std::string>();
        if (!value || !node->is_string())
            return fail(*node, full(key), "expected one of " + list);
        const auto it = std::find(words.begin(), words.end(), *value);
        if (it == words.end())
            return fail(*node, full(key), "\"" + *value + "\" is not one of " + list);
        index = static_cast<int>(it - words.begin());
    }

    // Keys in the file that the schema does not know.
    void checkUnknown() {
        for (const auto& [name, node] : root_) {
            const std::string s(name.str());
            if (!sections_.count(s)) {
                fail(node, s,
                     "unknown " + std::string(node.is_table() ? "section" : "key") +
                         suggestion(s, sections_));
                continue;
            }
            if (const toml::table* t = node.as_table())
                for (const auto& [k, value] : *t) {
                    const std::string key = s + "." + std::string(k.str());
                    if (!known_.count(key))
                        fail(value, key, "unknown key" + suggestion(key, known_));
                }
        }
    }

    // A message about a key whose value passed alone but not with the others.
    void failKey(const std::string& message) {
        const std::string key = message.substr(0, message.find(':'));
        const auto line = lines_.find(key);
        fail(line == lines_.end() ? 0 : line->second, message);
    }

    const std::optional<std::string>& error() const { return reader_.error(); }

private:
    std::string full(const std::string& key) const { return section_ + "." + key; }

    const toml::node* find(const std::string& key) {
        known_.insert(full(key));
        if (!current_)
            return nullptr;
        const toml::node* node = current_->get(key);
        if (node)
            lines_[full(key)] = node->source().begin.line;
        return node;
    }

    static std::string range(double lo, double hi) {
        std::ostringstream out;
        out << "(" << lo << ".." << hi << ")";
        return out.str();
    }
    static std::string range(long lo, long hi) { // as a double prints it, as before
        return range(static_cast<double>(lo), static_cast<double>(hi));
    }

    static std::string suggestion(const std::string& key, const std::set<std::string>& known) {
        std::string best;
        std::size_t bestDistance = 4;
        for (const auto& k : known) {
            const std::size_t d = editDistance(key, k);
            if (d < bestDistance) {
                bestDistance = d;
                best = k;
            }
        }
        return best.empty() ? std::string() : " (did you mean " + best + "?)";
    }

    void fail(const toml::node& node, const std::string& key, const std::string& what) {
        reader_.fail(node, key, what);
    }
    void fail(std::size_t line, const std::string& message) { reader_.fail(line, message); }

    const toml::table& root_;
    TomlReader& reader_;
    std::string section_;
    const toml::table* current_ = nullptr;
    std::set<std::string> sections_, known_;
    std::map<std::string, std::size_t> lines_;
};

class ExampleWriter final : public Binder {
public:
    void section(const std::string& name, const std::string& doc) override {
        out_ << "\n";
        comment(doc);
        out_ << "[" << name << "]\n";
    }
    void integer(const std::string& key, int& field, long lo, long hi,
                 const std::string& doc) override {
        comment(doc + " (" + std::to_string(lo) + ".." + std::to_string(hi) + ")");
        out_ << key << " = " << field << "\n";
    }
    void number(const std::string& key, double& field, double, double,
                const std::string& doc) override {
        comment(doc);
        out_ << key << " = " << formatNumber(field) << "\n";
    }
    void boolean(const std::string& key, bool& field, const std::string& doc) override {
        comment(doc);
        out_ << key << " = " << (field ? "true" : "false") << "\n";
    }
    void text(const std::string& key, std::string& field, const std::string& doc) override {
        comment(doc);
        out_ << key << " = " << toml::value<std::string>(field) << "\n";
    }
    void numbers(const std::string& key, std::vector<double*> fields,
                 const std::string& doc) override {
        comment(doc);
        out_ << key << " = [";
        for (std::size_t i = 0; i < fields.size(); ++i)
            out_ << (i ? ", " : "") << formatNumber(*fields[i]);
        out_ << "]\n";
    }
    void integers(const std::string& key, std::array<int, 8>& fields, long lo, long hi,
                  const std::string& doc) override {
        comment(doc + " (" + std::to_string(lo) + ".." + std::to_string(hi) + " each)");
        out_ << key << " = [";
        for (std::size_t i = 0; i < fields.size(); ++i)
            out_ << (i ? ", " : "") << fields[i];
        out_ << "]\n";
    }
    void choice(const std::string& key, int& index, const std::vector<std::string>& words,
                const std::string& doc) override {
        std::string list;
        for (const auto& w : words)
            list += (list.empty() ? "" : " | ") + w;
        comment(doc + " (" + list + ")");
        out_ << key << " = \"" << words[static_cast<std::size_t>(index)] << "\"\n";
    }
    std::string str() const { return out_.str(); }

private:
    void comment(const std::string& doc) {
        std::istringstream lines(doc);
        for (std::string l; std::getline(lines, l);)
            out_ << "# " << l << "\n";
    }
    std::ostringstream out_;
};

// What the [mqtt] keys say together that each alone does not.
std::optional<std::string> mqttProblem(const telemetry::MqttSettings& m) {
    if (!m.device.empty())
        if (auto bad = telemetry::badDevice(m.device); !bad.empty())
            return "mqtt.device: \"" + m.device + "\" " + bad;
    if (auto bad = telemetry::badPrefix(m.topicPrefix); !bad.empty())
        return "mqtt.topic_prefix: " + bad;
    if (auto bad = telemetry::badPrefix(m.discoveryPrefix); !bad.empty())
        return "mqtt.discovery_prefix: " + bad;
    if (m.enabled && m.host.empty() && m.socket.empty())
        return "mqtt.enabled: needs mqtt.host or mqtt.socket";
    if (!m.host.empty() && !m.socket.empty())
        return "mqtt.socket: give mqtt.host or mqtt.socket, not both";
    if (m.certFile.empty() != m.keyFile.empty())
        return "mqtt.cert_file: a client certificate needs both cert_file and key_file";
    if (!m.certFile.empty() && m.caFile.empty())
        return "mqtt.cert_file: a client certificate needs TLS (mqtt.ca_file)";
    if (m.retryMax < m.retryMin)
        return "mqtt.retry_max_s: must be at least retry_min_s";
    return std::nullopt;
}

} // namespace

tl::expected<Config, std::string> parse(std::string_view text, const std::string& source) {
    TomlReader reader(source);
    const std::optional<toml::table> root = reader.parse(text);
    if (!root)
        return tl::unexpected(*reader.error());
    Config config;
    Loader loader(*root, reader);
    describe(config, loader);
    loader.checkUnknown();
    if (!loader.error()) {
        if (auto bad = vision::validate(config.vision))
            loader.failKey(*bad);
        else if (config.ranging.span.minCm >= config.ranging.span.maxCm)
            loader.failKey("ranging.span_min_cm: must be less than ranging.span_max_cm");
        else if (config.ranging.methods != ranging::Methods::All && config.ranging.profile.empty())
            loader.failKey("ranging.methods: only \"all\" without a ranging.profile");
        else if (config.appliance.gestures.veryLongPress <= config.appliance.gestures.longPress)
            loader.failKey("measure.very_long_press_ms: must be longer than long_press_ms");
        else if (std::set<int>(config.lcd.pins.begin(), config.lcd.pins.end()).size() != 8)
            loader.failKey("lcd.pins: every PCF8574 bit may drive only one pin");
        else if (config.cameras.source == CameraSource::Replay && config.cameras.dataset.empty())
            loader.failKey("cameras.source: \"replay\" needs cameras.dataset");
        else if (auto mqtt = mqttProblem(config.mqtt))
            loader.failKey(*mqtt);
        else if (auto why = log::levelsError(config.log.levels))
            loader.failKey("log.levels: \"" + config.log.levels + "\" " + *why);
    }
    if (loader.error())
        return tl::unexpected(*loader.error());
    config.source = source;
    config.text = std::string(text);
    return config;
}

std::string formatNumber(double v) {
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
    std::string s(buf, end);
    if (s.find_first_of(".eEn") == std::string::npos)
        s += ".0";
    return s;
}

tl::expected<std::string, std::string> readText(const std::filesystem::path& path) {
    if (auto why = core::notRegularFile(path))
        return tl::unexpected(path.string() + ": " + *why);
    std::error_code ec;
    if (const auto size = std::filesystem::file_size(path, ec); !ec && size > kMaxTomlBytes)
        return tl::unexpected(path.string() + ": " + std::to_string(size) +
                              " bytes, more than a settings file or profile may have (" +
                              std::to_string(kMaxTomlBytes >> 10) + " KiB)");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return tl::unexpected(path.string() + ": cannot open: " + core::errnoText(errno));
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad())
        return tl::unexpected(path.string() + ": read error: " + core::errnoText(errno));
    return text.str();
}

tl::expected<Config, std::string> load(const std::filesystem::path& path) {
    return readText(path).and_then(
        [&](const std::string& text) { return parse(text, path.string()); });
}

std::string effective(const Config& config) {
    Config copy = config;
    ExampleWriter writer;
    describe(copy, writer);
    return "# rangefinder settings in effect\n" + writer.str();
}

std::string example() {
    Config defaults;
    ExampleWriter writer;
    describe(defaults, writer);
    return "# rangefinder settings (" + std::string(kDefaultPath) +
           ").\n# Every key is optional; the values below are the defaults. Generated by\n"
           "# `rangefinder config --example`; a key this file does not list is an error.\n" +
           writer.str();
}

} // namespace rangefinder::config
