# Camera drivers: FrameSource implementations and the recorded-frame dataset format.

add_library(rangefinder_camera dataset.cpp)
target_include_directories(rangefinder_camera PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rangefinder_camera PUBLIC opencv_core tl::expected PRIVATE opencv_imgcodecs)
