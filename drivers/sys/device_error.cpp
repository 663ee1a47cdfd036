// SPDX-License-Identifier: Apache-2.0
// errno -> the DeviceError kind.
#include "drivers/sys/device_error.h"

#include <cerrno>

namespace rangefinder::drivers {

DeviceError::Kind kindOfErrno(int errnum) {
    switch (errnum) {
    case ENOENT:
    case ENXIO:
    case ENOTDIR:
        return DeviceError::Kind::Missing;
    case EACCES:
    case EPERM:
        return DeviceError::Kind::Denied;
    case EBUSY:
    case EADDRINUSE:
        return DeviceError::Kind::Busy;
    case EIO:
    case EREMOTEIO:
    case ETIMEDOUT:
    case EAGAIN:
        return DeviceError::Kind::Io;
    case ENODEV:
    case EPIPE:
    case ESHUTDOWN:
        return DeviceError::Kind::Gone;
    case EINVAL:
    case ERANGE:
        return DeviceError::Kind::Invalid;
    default:
        return DeviceError::Kind::Failed;
    }
}

DeviceError deviceError(int errnum, std::string message) {
    return {kindOfErrno(errnum), errnum, std::move(message)};
}

} // namespace rangefinder::drivers
