# pSearchGrid: the convex grid and its string form, the track counts (src/searchgrid), and
# the app through InProcessComms.
moos_unit_test(test_convex_grid SOURCES test_convex_grid.cpp LIBS searchgrid
               LABELS unit searchgrid)
moos_unit_test(test_psearchgrid_app SOURCES test_psearchgrid_app.cpp LIBS psearchgrid_app moos_test_support
               LABELS unit searchgrid)
