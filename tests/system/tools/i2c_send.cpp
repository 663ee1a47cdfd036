// SPDX-License-Identifier: Apache-2.0
// rig_i2c_send: sends bytes to an I2C device with SMBus "send byte", one transfer per byte, as
// a PCF8574 LCD backpack takes them, so a scenario can draw on the simulated LCD bus.
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <linux/i2c-dev.h>
#include <linux/i2c.h>

#include "drivers/sys/unique_fd.h"

int main(int argc, char** argv) {
    std::string device = "/dev/i2c-0";
    std::string address = "0x27";
    std::vector<std::string> bytes;
    int delayUs = 0;
    CLI::App app{"Writes each byte as one SMBus send-byte transfer (I2C_SMBUS ioctl)."};
    app.add_option("--device", device, "i2c-dev node")->capture_default_str();
    app.add_option("--address", address, "7-bit address (hex)")->capture_default_str();
    app.add_option("--delay-us", delayUs, "pause after each byte");
    app.add_option("bytes", bytes, "hex bytes, e.g. 0x3c 38")->required();
    CLI11_PARSE(app, argc, argv);

    auto& sys = rangefinder::drivers::Sys::real();
    rangefinder::drivers::UniqueFd fd(sys, sys.open(device.c_str(), O_RDWR));
    if (!fd) {
        std::fprintf(stderr, "rig_i2c_send: %s: %s\n", device.c_str(), std::strerror(errno));
        return 1;
    }
    const unsigned long addr = std::stoul(address, nullptr, 16);
    if (sys.ioctl(fd.get(), I2C_SLAVE, reinterpret_cast<void*>(addr)) < 0) {
        std::fprintf(stderr, "rig_i2c_send: %s: I2C_SLAVE %s: %s\n", device.c_str(),
                     address.c_str(), std::strerror(errno));
        return 1;
    }
    for (const auto& text : bytes) {
        i2c_smbus_ioctl_data args{};
        args.read_write = I2C_SMBUS_WRITE;
        args.command = static_cast<std::uint8_t>(std::stoul(text, nullptr, 16));
        args.size = I2C_SMBUS_BYTE;
        if (sys.ioctl(fd.get(), I2C_SMBUS, &args) < 0) {
            std::fprintf(stderr, "rig_i2c_send: %s: send byte %s to %s: %s\n", device.c_str(),
                         text.c_str(), address.c_str(), std::strerror(errno));
            return 1;
        }
        if (delayUs > 0)
            std::this_thread::sleep_for(std::chrono::microseconds(delayUs));
    }
    return 0;
}
