# SPDX-License-Identifier: Apache-2.0
# The service: unit, sysusers, tmpfiles, udev rules and the polkit rule for power-off,
# installed with GNUInstallDirs, and checked by systemd's own tools (ctest label `unit`).
# Relative to the prefix: configure the device build with -DCMAKE_INSTALL_PREFIX=/usr so they
# land in /usr/lib/{systemd/system,sysusers.d,tmpfiles.d,udev/rules.d} and the settings in /etc;
# the package (debian/rules) puts the unit and the udev rules in /lib, as Debian 12 does.
set(RANGEFINDER_UNITDIR lib/systemd/system CACHE STRING "systemd units, under the prefix")
set(RANGEFINDER_UDEVDIR lib/udev/rules.d CACHE STRING "udev rules, under the prefix")

configure_file(rangefinderd.service.in ${CMAKE_CURRENT_BINARY_DIR}/rangefinderd.service @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rangefinderd.service DESTINATION ${RANGEFINDER_UNITDIR})
install(FILES rangefinder.sysusers DESTINATION lib/sysusers.d RENAME rangefinder.conf)
install(FILES rangefinder.tmpfiles DESTINATION lib/tmpfiles.d RENAME rangefinder.conf)
install(FILES 60-rangefinder.rules DESTINATION ${RANGEFINDER_UDEVDIR})
install(FILES 50-rangefinder-poweroff.rules
        DESTINATION ${CMAKE_INSTALL_DATAROOTDIR}/polkit-1/rules.d)

# systemd-analyze verify wants ExecStart to exist: check a copy that runs the built daemon.
if(BUILD_TESTING)
    set(CMAKE_INSTALL_FULL_BINDIR_SAVED ${CMAKE_INSTALL_FULL_BINDIR})
    set(CMAKE_INSTALL_FULL_BINDIR ${PROJECT_BINARY_DIR}/app/daemon)
    configure_file(rangefinderd.service.in ${CMAKE_CURRENT_BINARY_DIR}/check/rangefinderd.service
                   @ONLY)
    set(CMAKE_INSTALL_FULL_BINDIR ${CMAKE_INSTALL_FULL_BINDIR_SAVED})
    # Exposure at most 2.0 ("OK" or better); --threshold counts tenths.
    add_test(NAME systemd_unit_exposure_at_most_2
             COMMAND systemd-analyze security --offline=yes --threshold=20
                     ${CMAKE_CURRENT_BINARY_DIR}/check/rangefinderd.service)
    set_tests_properties(systemd_unit_exposure_at_most_2 PROPERTIES LABELS unit)
    # `cmake --install` into a staging folder puts every file where the unit looks for it.
    foreach(dir UNITDIR UDEVDIR) # relative ones are under the prefix, absolute ones as given
        cmake_path(ABSOLUTE_PATH RANGEFINDER_${dir} BASE_DIRECTORY ${CMAKE_INSTALL_PREFIX}
                   OUTPUT_VARIABLE ${dir}_full)
    endforeach()
    add_test(NAME install_layout
             COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/check_install.sh ${PROJECT_BINARY_DIR}
                     ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_FULL_BINDIR}
                     ${CMAKE_INSTALL_FULL_SYSCONFDIR} ${UNITDIR_full} ${UDEVDIR_full})
    set_tests_properties(install_layout PROPERTIES LABELS unit)
    if(TARGET rangefinderd) # app/daemon is added before this folder
        add_test(NAME systemd_unit_verifies COMMAND systemd-analyze verify
                 ${CMAKE_CURRENT_BINARY_DIR}/check/rangefinderd.service)
        set_tests_properties(systemd_unit_verifies PROPERTIES LABELS unit)
    endif()
    # With MQTT on: the drop-in `rangefinder config --mqtt-unit` writes, exposure at most 1.5.
    if(TARGET rangefinder)
        add_test(NAME systemd_unit_with_mqtt_exposure_at_most_1_5
                 COMMAND ${PROJECT_SOURCE_DIR}/tests/tools/check_mqtt_unit.sh
                         $<TARGET_FILE:rangefinder>
                         ${CMAKE_CURRENT_BINARY_DIR}/check/rangefinderd.service)
        set_tests_properties(systemd_unit_with_mqtt_exposure_at_most_1_5 PROPERTIES LABELS unit)
    endif()
endif()
