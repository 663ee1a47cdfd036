# SPDX-License-Identifier: Apache-2.0
# Unit tests of app/devices: the settings -> the driver objects and the state paths.
rangefinder_add_gtest(devices_test SOURCES devices_test.cpp
    LIBS rangefinder_devices rangefinder_test_support)
