# The contact pieces (src/contacts) and the plane geometry they add to src/geometry.
foreach(t relative_motion cpa_engine exclusion_filter contact_alert contact_manager
          collision_detector contact_flag colregs_situation)
  moos_unit_test(test_${t} SOURCES test_${t}.cpp LIBS contacts LABELS unit contacts)
endforeach()

# The contact behaviors as plugins in a helm (tests/support/PluginHelm.h).
set(plugins_bhv_avoid_collision BHV_AvoidCollision BHV_ConstantHeading BHV_ConstantSpeed)
set(plugins_bhv_avd_colregs BHV_AvdColregs BHV_AvdColregsV17 BHV_AvdColregsV19
    BHV_AvdColregsV22 BHV_ConstantHeading BHV_ConstantSpeed)
set(plugins_bhv_cut_range BHV_CutRange)
set(plugins_bhv_shadow BHV_Shadow)
set(plugins_bhv_trail BHV_Trail)
set(plugins_bhv_convoy BHV_ConvoyV21 BHV_Convoy)
foreach(t bhv_avoid_collision bhv_avd_colregs bhv_cut_range bhv_shadow bhv_trail bhv_convoy)
  moos_unit_test(test_${t} SOURCES test_${t}.cpp LIBS helm_test_support contacts
                 LABELS unit behaviors contacts ENV "IVP_BEHAVIOR_DIRS=${MOOSIVP_BEHAVIOR_OUTPUT_DIR}"
                 DEPENDS ${plugins_${t}})
endforeach()
moos_unit_test(test_convoy_core SOURCES test_convoy_core.cpp LIBS convoy_core LABELS unit contacts)

# The apps through InProcessComms.
moos_unit_test(test_pcontactmgr_app SOURCES test_pcontactmgr_app.cpp
               LIBS pcontactmgr_app moos_test_support LABELS unit contacts)
moos_unit_test(test_ufldcollisiondetect_app SOURCES test_ufldcollisiondetect_app.cpp
               LIBS ufldcollisiondetect_app moos_test_support LABELS unit contacts)
