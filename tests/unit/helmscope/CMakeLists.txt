# uHelmScope's model and screens (src/helmscope) from recorded helm posts.
moos_unit_test(test_helmscope SOURCES test_helmscope.cpp LIBS helmscope LABELS unit helmscope)
