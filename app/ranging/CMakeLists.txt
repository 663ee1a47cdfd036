# Ranging: blob measurements -> distance (models behind an interface), reading statistics.
add_library(rangefinder_ranging status.cpp polynomial.cpp area_cubic_model.cpp statistics.cpp
            reading.cpp)
target_include_directories(rangefinder_ranging PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rangefinder_ranging PUBLIC rangefinder_vision)
