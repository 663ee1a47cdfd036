# SPDX-License-Identifier: Apache-2.0
# The enclosure agrees with the software: enclosure_cad/parameters.scad read as text against app/ranging defaults.
rangefinder_add_gtest(enclosure_baseline_test SOURCES enclosure_baseline_test.cpp LIBS rangefinder_ranging)
