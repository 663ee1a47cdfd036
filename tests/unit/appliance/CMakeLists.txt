# SPDX-License-Identifier: Apache-2.0
# Unit tests of the appliance state machine, driven with fakes and a fake clock, and its diagram.
rangefinder_add_gtest(appliance_test SOURCES appliance_test.cpp state_diagram_test.cpp
    LIBS rangefinder_appliance)
