# ipaddrs.sh is a shell script, as in the original; it goes beside the programs in bin/.
configure_file(ipaddrs.sh ${CMAKE_BINARY_DIR}/bin/ipaddrs.sh COPYONLY)
