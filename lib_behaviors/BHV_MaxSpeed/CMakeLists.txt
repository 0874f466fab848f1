moos_behavior(BHV_MaxSpeed BHV_MaxSpeed.cpp)
