moos_behavior(BHV_Timer BHV_Timer.cpp)
