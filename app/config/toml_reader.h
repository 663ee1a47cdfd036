// SPDX-License-Identifier: Apache-2.0
// The one TOML reader of the settings and the profiles: parsing, typed values, FILE:LINE errors.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace rangefinder::config {

// Reads values out of one TOML document named `source` (the file) and keeps the first
// error, "SOURCE:LINE: KEY: what is wrong": the one to fix first. Included by app/config's
// sources only (toml++ stays inside app/config).
class TomlReader {
public:
    explicit TomlReader(std::string source) : source_(std::move(source)) {}

    // The document, or nullopt with the syntax error ("SOURCE:LINE: what") recorded.
    std::optional<toml::table> parse(std::string_view text);

    // The value as a number (a TOML integer or float), without judging it.
    static std::optional<double> number(const toml::node& node);
    // A string, else "KEY: expected a string in quotes".
    std::optional<std::string> text(const toml::node& node, const std::string& key);
    // An array of `count` finite numbers, else "KEY: expected an array of COUNT numbers".
    std::optional<std::vector<double>> numbers(const toml::node& node, const std::string& key,
                                               std::size_t count);

    void fail(const toml::node& node, const std::string& key, const std::string& what);
    void fail(std::size_t line, const std::string& message);
    const std::optional<std::string>& error() const { return error_; }
    const std::string& source() const { return source_; }

private:
    std::string source_;
    std::optional<std::string> error_;
};

} // namespace rangefinder::config
