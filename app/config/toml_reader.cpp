// SPDX-License-Identifier: Apache-2.0
// toml++ behind the reader: the parse, the type checks and the first error.
#include "app/config/toml_reader.h"

#include <cmath>

namespace rangefinder::config {

std::optional<toml::table> TomlReader::parse(std::string_view text) {
    try {
        return toml::parse(text, source_);
    } catch (const toml::parse_error& e) {
        fail(e.source().begin.line, std::string(e.description()));
        return std::nullopt;
    }
}

std::optional<double> TomlReader::number(const toml::node& node) {
    if (!(node.is_integer() || node.is_floating_point()))
        return std::nullopt;
    return node.value<double>();
}

std::optional<std::string> TomlReader::text(const toml::node& node, const std::string& key) {
    if (!node.is_string()) {
        fail(node, key, "expected a string in quotes");
        return std::nullopt;
    }
    return node.as_string()->get();
}

std::optional<std::vector<double>> TomlReader::numbers(const toml::node& node,
                                                       const std::string& key, std::size_t count) {
    const toml::array* array = node.as_array();
    const std::string want = "expected an array of " + std::to_string(count) + " numbers";
    if (!array || array->size() != count) {
        fail(node, key, want);
        return std::nullopt;
    }
    std::vector<double> out(count);
    for (std::size_t i = 0; i < count; ++i) {
        const auto value = (*array)[i].value<double>();
        if (!value || !std::isfinite(*value)) {
            fail(node, key, want);
            return std::nullopt;
        }
        out[i] = *value;
    }
    return out;
}

void TomlReader::fail(const toml::node& node, const std::string& key, const std::string& what) {
    fail(node.source().begin.line, key + ": " + what);
}

void TomlReader::fail(std::size_t line, const std::string& message) {
    if (!error_)
        error_ = source_ + ":" + std::to_string(line) + ": " + message;
}

} // namespace rangefinder::config
