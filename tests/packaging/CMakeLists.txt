# SPDX-License-Identifier: Apache-2.0
# The Debian packages (ctest label package): both built with build_deb.sh into the build tree's
# deb/ folder (the arm64 one with its unit tests run under qemu-user), then checked.
set(deb_dir ${PROJECT_BINARY_DIR}/deb)
set(build_deb ${CMAKE_CURRENT_SOURCE_DIR}/build_deb.sh)
set(check_deb ${CMAKE_CURRENT_SOURCE_DIR}/check_deb.sh)

# arm64: ~25 min from cold (the chroot, then 22 CPU-minutes of compiling), a few with ccache.
add_test(NAME package_arm64 COMMAND ${build_deb} arm64 --out ${deb_dir} --check --labels unit)
set_tests_properties(package_arm64 PROPERTIES LABELS package TIMEOUT 3600 RUN_SERIAL TRUE
                     FIXTURES_SETUP deb_arm64)
# amd64: the programs only (the test command has tested this build already), and the source.
add_test(NAME package_amd64 COMMAND ${build_deb} amd64 --out ${deb_dir} --nocheck)
set_tests_properties(package_amd64 PROPERTIES LABELS package TIMEOUT 1800 RUN_SERIAL TRUE
                     FIXTURES_SETUP deb_amd64)

foreach(arch amd64 arm64)
    foreach(check lintian hardening version)
        add_test(NAME package_${arch}_${check} COMMAND ${check_deb} ${check} ${deb_dir} ${arch})
        set_tests_properties(package_${arch}_${check} PROPERTIES LABELS package TIMEOUT 600
                             FIXTURES_REQUIRED deb_${arch})
    endforeach()
endforeach()
add_test(NAME package_arm64_lifecycle COMMAND ${check_deb} lifecycle ${deb_dir} arm64)
set_tests_properties(package_arm64_lifecycle PROPERTIES LABELS package TIMEOUT 600
                     FIXTURES_REQUIRED deb_arm64)
