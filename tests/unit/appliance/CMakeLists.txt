# SPDX-License-Identifier: Apache-2.0
# Unit tests of the appliance state machine, driven with fakes and a fake clock.
rangefinder_add_gtest(appliance_test SOURCES appliance_test.cpp LIBS rangefinder_appliance)
