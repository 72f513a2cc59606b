amloc_add_test(sim_test
  SOURCES sim_random_test.cc clearance_map_test.cc robot_simulator_test.cc localize_sim_test.cc
          office_map_test.cc campus_map_test.cc protocol_doc_test.cc
  LIBS amloc_test_support yaml-cpp)
target_compile_definitions(sim_test PRIVATE AMLOC_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps"
                                           AMLOC_PROTOCOL_DOC="${PROJECT_SOURCE_DIR}/docs/protocol.md")

# The same checks on office floors the generator draws from other seeds.
add_test(NAME "sim: office_variants"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_office_variants.sh $<TARGET_FILE:sim_test>
                 ${PROJECT_SOURCE_DIR}/maps/make_maps.py ${CMAKE_CURRENT_BINARY_DIR}/office_variants)
