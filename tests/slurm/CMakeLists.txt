# A real one-node Slurm cluster (munged, slurmctld, slurmd on localhost) runs a
# sharded experiment as a job array with a dependent merge job (about 15 s).
if(NOT TARGET amloc)
  return()
endif()
add_test(NAME "slurm: job_array_merged"
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_cluster_test.sh $<TARGET_FILE:amloc>
                 ${PROJECT_SOURCE_DIR}/maps ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties("slurm: job_array_merged" PROPERTIES TIMEOUT 180
                     SKIP_REGULAR_EXPRESSION "SKIP: ")
