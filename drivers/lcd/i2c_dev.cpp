// SPDX-License-Identifier: Apache-2.0
// The i2c-dev ioctls the LCD driver makes: I2C_SLAVE, I2C_FUNCS and SMBus send-byte.
#include "drivers/lcd/i2c_dev.h"

#include <linux/i2c-dev.h>
#include <linux/i2c.h>

namespace rangefinder::drivers::i2c {

static_assert(kSetAddress == I2C_SLAVE && kFunctions == I2C_FUNCS && kSmbus == I2C_SMBUS &&
              kFuncSmbusWriteByte == I2C_FUNC_SMBUS_WRITE_BYTE);

int setAddress(Sys& sys, int fd, int address) {
    // I2C_SLAVE takes the address itself, not a pointer to it.
    // NOLINTNEXTLINE(performance-no-int-to-ptr): the ioctl's argument is the address, by value
    return sys.ioctl(fd, I2C_SLAVE, reinterpret_cast<void*>(static_cast<std::uintptr_t>(address)));
}

int functions(Sys& sys, int fd, unsigned long& mask) {
    return sys.ioctl(fd, I2C_FUNCS, &mask);
}

int sendByte(Sys& sys, int fd, std::uint8_t byte) {
    i2c_smbus_ioctl_data request{};
    request.read_write = I2C_SMBUS_WRITE;
    request.command = byte; // a send-byte transfer carries its byte in the command field
    request.size = I2C_SMBUS_BYTE;
    request.data = nullptr;
    return sys.ioctl(fd, I2C_SMBUS, &request);
}

std::optional<std::uint8_t> sendByteOf(const void* smbusArgument) {
    if (!smbusArgument)
        return std::nullopt;
    const auto* request = static_cast<const i2c_smbus_ioctl_data*>(smbusArgument);
    if (request->read_write != I2C_SMBUS_WRITE || request->size != I2C_SMBUS_BYTE)
        return std::nullopt;
    return request->command;
}

int addressOf(const void* setAddressArgument) {
    return static_cast<int>(reinterpret_cast<std::uintptr_t>(setAddressArgument));
}

} // namespace rangefinder::drivers::i2c
