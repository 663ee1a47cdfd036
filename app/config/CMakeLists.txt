# SPDX-License-Identifier: Apache-2.0
# Settings: /etc/rangefinder/rangefinder.toml (toml++) -> one Config, with file:line errors;
# calibration profiles and the distance model they describe.
find_package(tomlplusplus REQUIRED)

add_library(rangefinder_config config.cpp schema.cpp profile.cpp toml_reader.cpp)
rangefinder_expose(rangefinder_config)
target_link_libraries(rangefinder_config
    PUBLIC rangefinder_vision rangefinder_ranging rangefinder_appliance_settings
           rangefinder_telemetry_settings tl::expected
    PRIVATE tomlplusplus::tomlplusplus rangefinder_log rangefinder_core)
install(FILES rangefinder.toml DESTINATION ${CMAKE_INSTALL_FULL_SYSCONFDIR}/rangefinder)
