# Offscreen rendering of a scene with OSMesa (docs/scene-and-rendering.md), PNG encoding and
# decoding with Boost.Iostreams' zlib (DEPENDENCIES §2f), baseline TIFF backgrounds and their
# .info geo-bounds. OSMesa's headers stay inside SceneRenderer.cpp.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_library(render STATIC GeoImage.cpp PngCodec.cpp SceneRenderer.cpp TiffReader.cpp)
target_include_directories(render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# OSMesa only, never libGL before it: glvnd's libGL would take the gl* calls and draw
# nothing (DEPENDENCIES §5.5).
target_link_libraries(render PUBLIC scene geodesy moos_util PRIVATE PkgConfig::OSMESA
                      Boost::iostreams project_warnings)
