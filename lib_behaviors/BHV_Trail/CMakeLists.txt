moos_behavior(BHV_Trail BHV_Trail.cpp)
