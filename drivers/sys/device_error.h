// SPDX-License-Identifier: Apache-2.0
// DeviceError: a trigger's or a display's failure as a kind the caller can act on, with its errno.
#pragma once

#include <string>

namespace rangefinder::drivers {

struct DeviceError {
    enum class Kind {
        Missing, // no such device, bus, line or socket folder (ENOENT, ENXIO): the settings
                 // or the wiring
        Denied,  // EACCES, EPERM: the service's user lacks a group (gpio, i2c) or a mode
        Busy,    // EBUSY, EADDRINUSE: another program holds it
        Io,      // a transfer failed (EIO, EREMOTEIO: no ACK; ETIMEDOUT): worth a retry
        Gone,    // it went away while in use (ENODEV, a hang-up)
        Invalid, // asked for what the device cannot do (a glyph slot, a line offset, a size)
        Failed,  // anything else; errno (if any) and the message say what
    };
    Kind kind = Kind::Failed;
    int errnum = 0;      // the errno behind it; 0 when there is none
    std::string message; // names the device and what failed: "/dev/i2c-1 0x27: no ACK ..."
};

// The kind an errno means for a device.
DeviceError::Kind kindOfErrno(int errnum);

// A DeviceError of the kind `errnum` means.
DeviceError deviceError(int errnum, std::string message);

} // namespace rangefinder::drivers
