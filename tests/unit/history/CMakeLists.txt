# SPDX-License-Identifier: Apache-2.0
# Unit tests of app/history: the store (schema, queries, errors, recovery), times, hashing.
rangefinder_add_gtest(history_test
    SOURCES history_test.cpp timestamp_test.cpp sha256_test.cpp backlog_test.cpp
    LIBS rangefinder_history rangefinder_test_support)
