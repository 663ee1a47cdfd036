// SPDX-License-Identifier: Apache-2.0
// EmulatedBus: an i2c-dev bus (behind the Sys seam) with the emulated LCD backpack on it, and its
// clock.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "drivers/lcd/sleeper.h"
#include "drivers/sys/sys.h"
#include "tests/tools/hd44780/hd44780_emulator.h"

namespace rangefinder::tools {

// Time for tests: sleeping advances it at once, and every sleep is recorded.
class FakeClock final : public drivers::Sleeper {
public:
    void sleepFor(std::chrono::nanoseconds duration) override;
    void advance(std::chrono::nanoseconds duration) { now_ += duration; }
    std::chrono::nanoseconds now() const { return now_; }
    std::chrono::nanoseconds slept() const { return slept_; }
    const std::vector<std::chrono::nanoseconds>& sleeps() const { return sleeps_; }

private:
    std::chrono::nanoseconds now_{0};
    std::chrono::nanoseconds slept_{0};
    std::vector<std::chrono::nanoseconds> sleeps_;
};

// /dev/i2c-N as i2c-stub shows it: SMBus transfers only (plain read()/write() fail with
// EOPNOTSUPP), one device at `address`. Each send-byte goes to the emulator at the clock's
// time and then takes the bus time of one transfer (~20 SCL periods: start, address, ACK,
// byte, ACK, stop). Faults are injected per transfer; every transfer can also be logged as
// the kernel's smbus_write trace line.
class EmulatedBus final : public drivers::Sys {
public:
    EmulatedBus(Hd44780Emulator& lcd, FakeClock& clock, std::string device = "/dev/i2c-1",
                int address = 0x27);

    // 0 = transfers take no time.
    void setBusHz(int hz) { busHz_ = hz; }
    std::chrono::nanoseconds transferTime() const;

    // The `count` transfers after the next `after` ones fail with `error` (EREMOTEIO: a NACK).
    void failTransfers(int error, int count = 1, int after = 0);
    // Opening the device fails with `error` (ENOENT: no such bus) `count` times.
    void failOpens(int error, int count = 1);
    // Every transfer fails with `error` until replug(); the module loses power, so when it
    // comes back it is in its power-on state (8-bit mode, port all high).
    void unplug(int error);
    void replug();

    int opens() const { return opens_; }
    int openFds() const { return openFds_; }
    int transfers() const { return transfers_; } // attempted, failed ones included
    int plainIo() const { return plainIo_; }     // read()/write() calls: wrong for i2c-stub
    std::vector<std::string>& trace() { return trace_; }
    void recordTrace(bool on) { recordTrace_ = on; }

    int open(const char* path, int flags) override;
    int close(int fd) override;
    int ioctl(int fd, unsigned long request, void* arg) override;
    void* mmap(void*, std::size_t, int, int, int, off_t) override;
    int munmap(void*, std::size_t) override;
    int poll(struct pollfd*, nfds_t, int) override;
    ssize_t read(int, void*, std::size_t) override;
    ssize_t write(int, const void*, std::size_t) override;

private:
    int transfer(std::uint8_t byte);

    Hd44780Emulator& lcd_;
    FakeClock& clock_;
    std::string device_;
    int address_;
    int busHz_ = 100'000;
    int selected_ = -1;
    int opens_ = 0;
    int openFds_ = 0;
    int nextFd_ = 3;
    int transfers_ = 0;
    int plainIo_ = 0;
    int faultError_ = 0;
    int faultAfter_ = 0;
    int faultCount_ = 0;
    int openError_ = 0;
    int openFaults_ = 0;
    int unplugError_ = 0;
    bool recordTrace_ = false;
    std::vector<std::string> trace_;
};

} // namespace rangefinder::tools
