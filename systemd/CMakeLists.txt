# The service: unit, sysusers, tmpfiles, udev rules and the polkit rule for power-off,
# installed with GNUInstallDirs, and checked by systemd's own tools (ctest label `unit`).
set(RANGEFINDER_UNITDIR ${CMAKE_INSTALL_PREFIX}/lib/systemd/system CACHE PATH "systemd units")
set(RANGEFINDER_UDEVDIR ${CMAKE_INSTALL_PREFIX}/lib/udev/rules.d CACHE PATH "udev rules")

configure_file(rangefinderd.service.in ${CMAKE_CURRENT_BINARY_DIR}/rangefinderd.service @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rangefinderd.service DESTINATION ${RANGEFINDER_UNITDIR})
install(FILES rangefinder.sysusers DESTINATION ${CMAKE_INSTALL_PREFIX}/lib/sysusers.d
        RENAME rangefinder.conf)
install(FILES rangefinder.tmpfiles DESTINATION ${CMAKE_INSTALL_PREFIX}/lib/tmpfiles.d
        RENAME rangefinder.conf)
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
    if(TARGET rangefinderd) # app/daemon is added before this folder
        add_test(NAME systemd_unit_verifies COMMAND systemd-analyze verify
                 ${CMAKE_CURRENT_BINARY_DIR}/check/rangefinderd.service)
        set_tests_properties(systemd_unit_verifies PROPERTIES LABELS unit)
    endif()
endif()
