// SPDX-License-Identifier: Apache-2.0
// EmulatedBus: the fake i2c-dev behind the Sys seam that feeds the HD44780 emulator.
#include "tests/tools/hd44780/emulated_bus.h"

#include <cerrno>
#include <cstdio>

#include "drivers/lcd/i2c_dev.h"

namespace rangefinder::tools {

void FakeClock::sleepFor(std::chrono::nanoseconds duration) {
    now_ += duration;
    slept_ += duration;
    sleeps_.push_back(duration);
}

EmulatedBus::EmulatedBus(Hd44780Emulator& lcd, FakeClock& clock, std::string device, int address)
    : lcd_(lcd), clock_(clock), device_(std::move(device)), address_(address) {}

std::chrono::nanoseconds EmulatedBus::transferTime() const {
    if (busHz_ <= 0)
        return std::chrono::nanoseconds(0);
    return std::chrono::nanoseconds(20'000'000'000LL / busHz_);
}

void EmulatedBus::failTransfers(int error, int count, int after) {
    faultError_ = error;
    faultCount_ = count;
    faultAfter_ = after;
}

void EmulatedBus::failOpens(int error, int count) {
    openError_ = error;
    openFaults_ = count;
}

void EmulatedBus::unplug(int error) {
    unplugError_ = error;
}

void EmulatedBus::replug() {
    unplugError_ = 0;
    lcd_.powerCycle(clock_.now());
}

int EmulatedBus::open(const char* path, int) {
    if (openFaults_ > 0) {
        --openFaults_;
        errno = openError_;
        return -1;
    }
    if (device_ != path) {
        errno = ENOENT;
        return -1;
    }
    ++opens_;
    ++openFds_;
    return nextFd_++;
}

int EmulatedBus::close(int) {
    --openFds_;
    return 0;
}

int EmulatedBus::ioctl(int, unsigned long request, void* arg) {
    if (request == drivers::i2c::kFunctions) {
        // i2c-stub's functionality: quick, byte, byte data, word data, I2C block.
        *static_cast<unsigned long*>(arg) = drivers::i2c::kFuncSmbusWriteByte | 0x00020000 |
                                            0x00180000 | 0x00600000 | 0x0C000000 | 0x00010000;
        return 0;
    }
    if (request == drivers::i2c::kSetAddress) {
        selected_ = drivers::i2c::addressOf(arg);
        return 0;
    }
    if (request == drivers::i2c::kSmbus) {
        const auto byte = drivers::i2c::sendByteOf(arg);
        if (!byte) {
            errno = EOPNOTSUPP; // only send-byte is emulated
            return -1;
        }
        return transfer(*byte);
    }
    errno = ENOTTY;
    return -1;
}

int EmulatedBus::transfer(std::uint8_t byte) {
    ++transfers_;
    if (recordTrace_) {
        char line[128];
        const auto t = clock_.now().count();
        std::snprintf(line, sizeof line,
                      "    rangefinderd-93      [000] .....  %lld.%06lld: smbus_write: i2c-%d "
                      "a=%03x f=0000 c=%x BYTE l=0 []",
                      static_cast<long long>(t / 1'000'000'000),
                      static_cast<long long>(t % 1'000'000'000 / 1000), 1, selected_, byte);
        trace_.emplace_back(line);
    }
    int error = unplugError_;
    if (!error && faultCount_ > 0) {
        if (faultAfter_ > 0) {
            --faultAfter_;
        } else {
            --faultCount_;
            error = faultError_;
        }
    }
    if (!error && selected_ != address_)
        error = ENXIO; // nobody ACKs at that address
    clock_.advance(transferTime());
    if (error) {
        errno = error;
        return -1;
    }
    lcd_.write(byte, clock_.now()); // the PCF8574 drives its port once the byte is ACKed
    return 0;
}

void* EmulatedBus::mmap(void*, std::size_t, int, int, int, off_t) {
    errno = ENODEV;
    return reinterpret_cast<void*>(-1);
}

int EmulatedBus::munmap(void*, std::size_t) {
    errno = EINVAL;
    return -1;
}

int EmulatedBus::poll(struct pollfd*, nfds_t, int) {
    errno = EINVAL;
    return -1;
}

ssize_t EmulatedBus::read(int, void*, std::size_t) {
    ++plainIo_;
    errno = EOPNOTSUPP;
    return -1;
}

ssize_t EmulatedBus::write(int, const void*, std::size_t) {
    ++plainIo_;
    errno = EOPNOTSUPP;
    return -1;
}

} // namespace rangefinder::tools
