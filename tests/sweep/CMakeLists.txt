# catenary-cli sweep under mpirun (2 processes on the tiny study); skipped without mpirun.
find_program(CATENARY_MPIRUN mpirun)
if(CATENARY_MPIRUN)
  add_test(NAME sweep.mpirun
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-mpi-sweep.sh $<TARGET_FILE:catenary-cli>
            ${CMAKE_CURRENT_SOURCE_DIR}/tiny-study.json ${CMAKE_CURRENT_BINARY_DIR}/sweep-mpirun-out)
  set_tests_properties(sweep.mpirun PROPERTIES LABELS mpi TIMEOUT 60
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()
