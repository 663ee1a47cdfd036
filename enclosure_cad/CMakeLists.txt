# SPDX-License-Identifier: Apache-2.0
# Enclosure checks (ctest label cad): every part renders to one closed STL, the design asserts hold and fire, the BOM is current.
find_program(OPENSCAD_EXECUTABLE openscad)
find_program(ADMESH_EXECUTABLE admesh)
if(NOT BUILD_TESTING)
    return()
endif()
if(NOT OPENSCAD_EXECUTABLE OR NOT ADMESH_EXECUTABLE)
    message(WARNING "openscad or admesh not found: the enclosure (cad) tests are not registered")
    return()
endif()

set(cad_out ${CMAKE_CURRENT_BINARY_DIR}/stl)
set(cad_check ${CMAKE_CURRENT_SOURCE_DIR}/check.sh)
# one test per part, so ctest -j runs the CGAL renders side by side
foreach(part body_bottom body_top camera_bar camera_clamp lcd_bezel grip grip_door trigger)
    add_test(NAME cad_part_${part} COMMAND ${cad_check} --out ${cad_out} ${part})
endforeach()
# the other selectable parts: the bare camera board and the panel push button
add_test(NAME cad_variant_uvc32 COMMAND ${cad_check} --out ${cad_out}/uvc32 --define "camera=\"uvc32\""
         camera_bar camera_clamp)
add_test(NAME cad_variant_panel16 COMMAND ${cad_check} --out ${cad_out}/panel16 --define "trigger_switch=\"panel16\""
         body_bottom grip grip_door trigger)
add_test(NAME cad_assembly COMMAND ${cad_check} --out ${cad_out} --assembly)
add_test(NAME cad_asserts_fire COMMAND ${cad_check} --out ${cad_out}/asserts --asserts)
add_test(NAME cad_bom COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bom.sh --check)
get_property(cad_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${cad_tests} PROPERTIES LABELS cad TIMEOUT 300)
