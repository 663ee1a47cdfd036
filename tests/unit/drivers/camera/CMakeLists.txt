# Unit tests of drivers/camera: the dataset format, and the sources through the syscall seam.
rangefinder_add_gtest(dataset_test SOURCES dataset_test.cpp
    LIBS rangefinder_camera rangefinder_test_support opencv_imgcodecs)
