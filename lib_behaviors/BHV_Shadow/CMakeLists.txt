moos_behavior(BHV_Shadow BHV_Shadow.cpp)
