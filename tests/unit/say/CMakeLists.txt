# iSay: requests, queue order, pacing and commands (src/say), and the app through
# InProcessComms with a stand-in speech program (no sound device needed).
moos_unit_test(test_say SOURCES test_say.cpp LIBS isay_app moos_test_support LABELS unit say)
