// SPDX-License-Identifier: Apache-2.0
// SMBus trace lines: the kernel's `smbus_write` trace event, parsed into the bytes put on the bus.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace rangefinder::tools {

struct SmbusWrite {
    int adapter = 0;                              // i2c-N
    int address = 0;                              // 7-bit
    std::optional<std::chrono::nanoseconds> time; // the tracer's timestamp, when the line has one
    std::vector<std::uint8_t> bytes;              // as they follow the address on the wire
};

// Parses one line of /sys/kernel/tracing/trace (or trace_pipe) such as
//   rangefinderd-93 [000] ..... 12.345678: smbus_write: i2c-0 a=027 f=0000 c=48 BYTE l=0 []
// or just its event part ("smbus_write: i2c-0 a=027 ..."). A send-byte (BYTE) carries its
// byte in c=; BYTE_DATA, WORD_DATA and the block writes send c= then the bytes listed in
// [..] (hex, '-'-separated; an I2C block write without the event's leading length byte).
// QUICK, the process calls and anything that is not an smbus_write line are empty.
std::optional<SmbusWrite> parseSmbusWrite(std::string_view line);

} // namespace rangefinder::tools
