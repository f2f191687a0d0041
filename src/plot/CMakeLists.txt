# rockshed::plot — figures with PLplot (Debian: libplplot-dev, plplot-driver-cairo).
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
add_library(rockshed_plot STATIC figure.cpp)
add_library(rockshed::plot ALIAS rockshed_plot)
target_include_directories(rockshed_plot PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(rockshed_plot PRIVATE PkgConfig::PLPLOT rockshed::warnings)
