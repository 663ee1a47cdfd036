# Unit tests of app/config: defaults, every kind of bad setting, the installed example.
rangefinder_add_gtest(config_test SOURCES config_test.cpp LIBS rangefinder_config)
