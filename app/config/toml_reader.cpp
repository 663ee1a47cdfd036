// SPDX-License-Identifier: Apache-2.0
// toml++ behind the reader: the parse, the type checks and the first error.
#include "app/config/toml_reader.h"

#include <cmath>

namespace rangefinder::config {
namespace {

bool isBareKeyChar(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
}

// Where a dotted key first nests deeper than kMaxKeyDepth: toml++ recurses once per part and
// overflows the stack on tens of thousands, so such a text is refused before it parses.
// Strings and comments are skipped; a chain is key parts joined by dots (a float is one dot).
class KeyDepthScan {
public:
    explicit KeyDepthScan(std::string_view text) : text_(text) {}

    // The line of the first over-deep key, or nullopt.
    std::optional<std::size_t> overDeepLine() {
        for (i_ = 0; i_ < text_.size(); ++i_) {
            const char c = text_[i_];
            if (c == '\n') {
                ++line_;
                chain_ = 0;
            } else if (c == '#') {
                skipTo("\n", false);
                --i_; // the newline is counted above
            } else if (c == '"' || c == '\'') {
                skipString(c);
            } else if (c == '.') {
                if (++chain_ > kMaxKeyDepth)
                    return line_;
            } else if (!isBareKeyChar(c) && c != ' ' && c != '\t') {
                chain_ = 0;
            }
        }
        return std::nullopt;
    }

private:
    // Moves i_ to the last character of `end` (or of the text), counting lines.
    void skipTo(std::string_view end, bool escapes) {
        for (++i_; i_ < text_.size(); ++i_) {
            if (escapes && text_[i_] == '\\') {
                ++i_;
                continue;
            }
            if (text_.compare(i_, end.size(), end) == 0) {
                i_ += end.size() - 1;
                return;
            }
            if (text_[i_] == '\n')
                ++line_;
        }
    }
    void skipString(char quote) {
        const std::string triple(3, quote);
        const bool multi = text_.compare(i_, 3, triple) == 0;
        if (multi)
            i_ += 2;
        skipTo(multi ? std::string_view(triple) : std::string_view(&quote, 1), quote == '"');
    }

    std::string_view text_;
    std::size_t i_ = 0, line_ = 1, chain_ = 0;
};

} // namespace

std::optional<toml::table> TomlReader::parse(std::string_view text) {
    if (text.size() > kMaxTomlBytes) {
        fail(1, std::to_string(text.size()) +
                    " bytes, more than a settings file or profile may "
                    "have (" +
                    std::to_string(kMaxTomlBytes >> 10) + " KiB)");
        return std::nullopt;
    }
    if (const auto line = KeyDepthScan(text).overDeepLine()) {
        fail(*line, "a key nested more than " + std::to_string(kMaxKeyDepth) +
                        " parts deep (no rangefinder key has more than 3)");
        return std::nullopt;
    }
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
