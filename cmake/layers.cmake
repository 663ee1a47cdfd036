# SPDX-License-Identifier: Apache-2.0
# Include paths by layer: a library exposes its own folder's headers and nothing else.

# rangefinder_expose(<target> [FOLDER <folder>] [HEADERS <header>...])
#
# Makes `#include "<folder>/<header>"` work for <target> and for what links it, and only
# for them: <folder> (default: the current source folder, relative to the project) is linked
# into ${PROJECT_BINARY_DIR}/include/<target>/<folder> and that root becomes the target's
# include path. A library thus sees the headers of the libraries it links (and theirs, when
# linked PUBLIC), never the whole source tree. With HEADERS, only those files are exposed
# (a header-only part of a folder, such as the appliance's settings).
function(rangefinder_expose target)
    cmake_parse_arguments(arg "" "FOLDER" "HEADERS" ${ARGN})
    if(NOT arg_FOLDER)
        file(RELATIVE_PATH arg_FOLDER ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
    endif()
    set(root ${PROJECT_BINARY_DIR}/include/${target})
    set(source ${PROJECT_SOURCE_DIR}/${arg_FOLDER})
    file(REMOVE_RECURSE ${root})
    if(arg_HEADERS)
        file(MAKE_DIRECTORY ${root}/${arg_FOLDER})
        foreach(header IN LISTS arg_HEADERS)
            file(CREATE_LINK ${source}/${header} ${root}/${arg_FOLDER}/${header} SYMBOLIC)
        endforeach()
    else()
        get_filename_component(parent ${root}/${arg_FOLDER} DIRECTORY)
        file(MAKE_DIRECTORY ${parent})
        file(CREATE_LINK ${source} ${root}/${arg_FOLDER} SYMBOLIC)
    endif()
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "INTERFACE_LIBRARY")
        target_include_directories(${target} INTERFACE $<BUILD_INTERFACE:${root}>)
    else()
        target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}>)
    endif()
    rangefinder_layer_member(${target} FOLDER ${arg_FOLDER})
    set_property(TARGET ${target} PROPERTY RANGEFINDER_HEADERS "${arg_HEADERS}")
endfunction()

# rangefinder_layer_member(<target> [FOLDER <folder>]): a library or program whose links the
# layer check compares with the table (rangefinder_expose registers its targets itself).
function(rangefinder_layer_member target)
    cmake_parse_arguments(arg "" "FOLDER" "" ${ARGN})
    if(NOT arg_FOLDER)
        file(RELATIVE_PATH arg_FOLDER ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
    endif()
    set_property(GLOBAL APPEND PROPERTY RANGEFINDER_LAYER_TARGETS ${target})
    set_property(TARGET ${target} PROPERTY RANGEFINDER_FOLDER ${arg_FOLDER})
endfunction()

# Writes what every registered target links (directly, PUBLIC and PRIVATE) to <file>, one line
# per target: "<target> <folder>[<headers>]: <link> <link> ...", the headers only when it
# exposes some rather than its folder. The layer check (ctest -L lint) compares it with the
# table in docs/architecture.md.
function(rangefinder_write_links file)
    get_property(targets GLOBAL PROPERTY RANGEFINDER_LAYER_TARGETS)
    set(content "")
    foreach(target IN LISTS targets)
        get_target_property(folder ${target} RANGEFINDER_FOLDER)
        get_target_property(headers ${target} RANGEFINDER_HEADERS)
        if(headers)
            string(REPLACE ";" "," headers "${headers}")
            string(APPEND folder "[${headers}]")
        endif()
        get_target_property(type ${target} TYPE)
        if(type STREQUAL "INTERFACE_LIBRARY")
            set(links "$<TARGET_PROPERTY:${target},INTERFACE_LINK_LIBRARIES>")
        else()
            set(links "$<TARGET_PROPERTY:${target},LINK_LIBRARIES>")
        endif()
        string(APPEND content "${target} ${folder}: $<JOIN:${links}, >\n")
    endforeach()
    file(GENERATE OUTPUT ${file} CONTENT "${content}")
endfunction()
