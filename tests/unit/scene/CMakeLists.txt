moos_unit_test(test_scene_color SOURCES test_scene_color.cpp LIBS scene LABELS unit scene)
moos_unit_test(test_geo_shapes SOURCES test_geo_shapes.cpp LIBS scene LABELS unit scene)
moos_unit_test(test_scene_vehicles SOURCES test_scene_vehicles.cpp LIBS scene LABELS unit scene)
moos_unit_test(test_scene_settings SOURCES test_scene_settings.cpp LIBS scene LABELS unit scene)
moos_unit_test(test_scene_stream SOURCES test_scene_stream.cpp LIBS scene LABELS unit scene)
moos_unit_test(test_scene_page_json SOURCES test_scene_page_json.cpp LIBS scene Boost::json
               LABELS unit scene)
