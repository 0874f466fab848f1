moos_behavior(BHV_CutRange BHV_CutRange.cpp)
