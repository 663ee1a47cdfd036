# SPDX-License-Identifier: Apache-2.0
# The syscall seam every driver goes through, so driver logic is unit-tested with fakes, and
# the errors of devices as kinds.
add_library(rangefinder_sys sys.cpp device_error.cpp)
rangefinder_expose(rangefinder_sys)
