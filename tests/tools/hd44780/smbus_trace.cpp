// SPDX-License-Identifier: Apache-2.0
// Parses the kernel's smbus_write trace event ("i2c-0 a=027 f=0000 c=48 BYTE l=0 []").
#include "tests/tools/hd44780/smbus_trace.h"

#include <cctype>
#include <charconv>
#include <string>

namespace rangefinder::tools {
namespace {

std::optional<unsigned> number(std::string_view text, int base) {
    unsigned value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value, base);
    if (ec != std::errc() || end != text.data() + text.size())
        return std::nullopt;
    return value;
}

// The text after `key` up to the next space.
std::optional<std::string_view> field(std::string_view text, std::string_view key) {
    const std::size_t at = text.find(key);
    if (at == std::string_view::npos)
        return std::nullopt;
    text.remove_prefix(at + key.size());
    return text.substr(0, text.find(' '));
}

// "12.345678" just before ": smbus_write:" in the tracer's prefix.
std::optional<std::chrono::nanoseconds> timestamp(std::string_view prefix) {
    while (!prefix.empty() && prefix.back() == ' ')
        prefix.remove_suffix(1);
    const std::size_t start = prefix.find_last_of(' ');
    const std::string_view stamp =
        start == std::string_view::npos ? prefix : prefix.substr(start + 1);
    const std::size_t dot = stamp.find('.');
    if (dot == std::string_view::npos || dot == 0)
        return std::nullopt;
    const auto seconds = number(stamp.substr(0, dot), 10);
    std::string fraction(stamp.substr(dot + 1));
    if (!seconds || fraction.empty() || fraction.size() > 9)
        return std::nullopt;
    fraction.resize(9, '0');
    const auto nanos = number(fraction, 10);
    if (!nanos)
        return std::nullopt;
    return std::chrono::seconds(*seconds) + std::chrono::nanoseconds(*nanos);
}

} // namespace

std::optional<SmbusWrite> parseSmbusWrite(std::string_view line) {
    constexpr std::string_view kEvent = "smbus_write: ";
    const std::size_t at = line.find(kEvent);
    if (at == std::string_view::npos)
        return std::nullopt;
    std::string_view event = line.substr(at + kEvent.size());
    SmbusWrite write;
    if (at >= 1 && line[at - 1] == ' ' && at >= 2 && line[at - 2] == ':')
        write.time = timestamp(line.substr(0, at - 2));

    const auto adapter = field(event, "i2c-");
    const auto address = field(event, "a=");
    const auto command = field(event, "c=");
    const auto length = field(event, "l=");
    if (!adapter || !address || !command || !length)
        return std::nullopt;
    const auto adapterNumber = number(*adapter, 10);
    const auto addressNumber = number(*address, 16);
    const auto commandByte = number(*command, 16);
    const auto count = number(*length, 10);
    if (!adapterNumber || !addressNumber || !commandByte || *commandByte > 0xFF || !count)
        return std::nullopt;
    write.adapter = static_cast<int>(*adapterNumber);
    write.address = static_cast<int>(*addressNumber);
    write.bytes.push_back(static_cast<std::uint8_t>(*commandByte));

    // The protocol name sits between c= and l=.
    const std::size_t protocolAt = event.find(' ', event.find("c=")) + 1;
    const std::string_view protocol =
        event.substr(protocolAt, event.find(' ', protocolAt) - protocolAt);
    if (protocol == "BYTE")
        return write;
    const bool listed = protocol == "BYTE_DATA" || protocol == "WORD_DATA" ||
                        protocol == "BLOCK_DATA" || protocol == "I2C_BLOCK_DATA";
    if (!listed)
        return std::nullopt; // QUICK carries no byte; the calls also read

    const std::size_t open = event.find('[');
    const std::size_t close = event.find(']', open);
    if (open == std::string_view::npos || close == std::string_view::npos)
        return std::nullopt;
    std::string_view list = event.substr(open + 1, close - open - 1);
    while (!list.empty()) {
        const std::size_t dash = list.find('-');
        const auto byte = number(list.substr(0, dash), 16);
        if (!byte || *byte > 0xFF)
            return std::nullopt;
        write.bytes.push_back(static_cast<std::uint8_t>(*byte));
        list = dash == std::string_view::npos ? std::string_view() : list.substr(dash + 1);
    }
    if (write.bytes.size() != *count + 1)
        return std::nullopt;
    // The event copies a block with its length byte first; SMBus block writes send that
    // byte, I2C block writes do not.
    if (protocol == "I2C_BLOCK_DATA" && write.bytes.size() > 1)
        write.bytes.erase(write.bytes.begin() + 1);
    return write;
}

} // namespace rangefinder::tools
