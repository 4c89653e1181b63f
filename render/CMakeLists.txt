# render: off-screen pictures (DESIGN.md §7) — OSMesa for GL without a display, FreeType for text,
# libpng for the files.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)

add_library(gyro_render image.cpp colormap.cpp ticks.cpp contours.cpp font.cpp canvas.cpp slice_view.cpp plot.cpp isosurface.cpp view3d.cpp vtk.cpp)
target_link_libraries(gyro_render PUBLIC gyro_core PRIVATE PkgConfig::OSMESA PNG::PNG Freetype::Freetype)
