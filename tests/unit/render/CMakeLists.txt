moos_unit_test(test_png_codec SOURCES test_png_codec.cpp LIBS render LABELS unit render)
moos_unit_test(test_tiff_reader SOURCES test_tiff_reader.cpp LIBS render Boost::iostreams
               LABELS unit render)
moos_unit_test(test_scene_renderer SOURCES test_scene_renderer.cpp LIBS render
               LABELS unit render)
