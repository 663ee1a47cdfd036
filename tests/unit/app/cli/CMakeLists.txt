# Unit tests of the `rangefinder` command's subcommands, run in-process through cli::run.
rangefinder_add_gtest(press_command_test SOURCES press_command_test.cpp
                      LIBS rangefinder_cli rangefinder_gpio)
