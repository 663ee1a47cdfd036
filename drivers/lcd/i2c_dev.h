// SPDX-License-Identifier: Apache-2.0
// The i2c-dev requests of the LCD driver, named without kernel headers so test fakes can decode
// them.
#pragma once

#include <cstdint>
#include <optional>

#include "drivers/sys/sys.h"

namespace rangefinder::drivers::i2c {

// The kernel ABI values (i2c-dev.h, i2c.h); i2c_dev.cpp checks them against the headers.
inline constexpr unsigned long kSetAddress = 0x0703;             // I2C_SLAVE
inline constexpr unsigned long kFunctions = 0x0705;              // I2C_FUNCS
inline constexpr unsigned long kSmbus = 0x0720;                  // I2C_SMBUS
inline constexpr unsigned long kFuncSmbusWriteByte = 0x00040000; // I2C_FUNC_SMBUS_WRITE_BYTE

// Each is one ioctl through `sys`; -1 and errno on failure, like the call.
int setAddress(Sys& sys, int fd, int address);
int functions(Sys& sys, int fd, unsigned long& mask);
int sendByte(Sys& sys, int fd, std::uint8_t byte);

// For fakes: the byte of an I2C_SMBUS argument when it is a send-byte write, else empty;
// and the address an I2C_SLAVE argument carries.
std::optional<std::uint8_t> sendByteOf(const void* smbusArgument);
int addressOf(const void* setAddressArgument);

} // namespace rangefinder::drivers::i2c
