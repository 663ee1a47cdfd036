# SPDX-License-Identifier: Apache-2.0
# Unit tests of app/config: defaults, every kind of bad setting, the installed example, profiles.
rangefinder_add_gtest(config_test SOURCES config_test.cpp
                      LIBS rangefinder_config rangefinder_test_support)
rangefinder_add_gtest(profile_test SOURCES profile_test.cpp
                      LIBS rangefinder_config rangefinder_test_support)
