# Unit tests of the `rangefinder` subcommands, run in-process.
rangefinder_add_gtest(list_cameras_command_test SOURCES list_cameras_command_test.cpp
    LIBS rangefinder_cli nlohmann_json::nlohmann_json)
