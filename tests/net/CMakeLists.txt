find_package(Threads REQUIRED)

amloc_add_test(net_test
  SOURCES tcp_link_test.cc reconnecting_source_test.cc
  LIBS amloc_net Threads::Threads)

# The live link with two processes over loopback: a simulated robot serving its
# stream and the localizer consuming it; then the robot killed mid-stream, and
# the localizer interrupted by SIGINT.
if(TARGET amloc)
  add_test(NAME live_link_converges
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_link_test.sh converge $<TARGET_FILE:amloc>
                   ${PROJECT_SOURCE_DIR}/maps ${CMAKE_CURRENT_BINARY_DIR}/live_converge)
  add_test(NAME live_link_robot_killed
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_link_test.sh kill $<TARGET_FILE:amloc>
                   ${PROJECT_SOURCE_DIR}/maps ${CMAKE_CURRENT_BINARY_DIR}/live_kill)
  add_test(NAME live_link_sigint
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_link_test.sh sigint $<TARGET_FILE:amloc>
                   ${PROJECT_SOURCE_DIR}/maps ${CMAKE_CURRENT_BINARY_DIR}/live_sigint)
  add_test(NAME live_link_reconnects
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/live_link_test.sh reconnect $<TARGET_FILE:amloc>
                   ${PROJECT_SOURCE_DIR}/maps ${CMAKE_CURRENT_BINARY_DIR}/live_reconnect)
  set_tests_properties(live_link_converges live_link_robot_killed live_link_sigint
                       live_link_reconnects PROPERTIES TIMEOUT 60)
endif()
