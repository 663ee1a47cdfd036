# SPDX-License-Identifier: Apache-2.0
# Unit tests of base/core: errno in words.
rangefinder_add_gtest(core_test SOURCES errno_text_test.cpp LIBS rangefinder_core)
