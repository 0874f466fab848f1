# The uField engines (src/ufield) without MOOS, and the five apps through InProcessComms.
foreach(t host_record pshare_routes bridge_spec node_broker shore_broker node_message
          comms_range node_comms message_handler host_info xy_comms_pulse)
  moos_unit_test(test_${t} SOURCES test_${t}.cpp LIBS ufield LABELS unit ufield)
endforeach()
moos_unit_test(test_ufield_apps SOURCES test_ufield_apps.cpp
               LIBS phostinfo_app ufldnodebroker_app ufldshorebroker_app ufldnodecomms_app
                    ufldmessagehandler_app
               LABELS unit ufield)
