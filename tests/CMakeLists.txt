# Test layers (unit, regression and verification, end-to-end):
#  unit/*.cc      GoogleTest unit, regression and verification tests (one binary)
#  cli/*.sh       end-to-end tests of build/tsunamix (exit codes, outputs, MPI)
# Every test carries the label "quick" (scripts/test) or "long".
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cc)
if(NOT TARGET tsunamix_coupling)
  list(FILTER UNIT_SOURCES EXCLUDE REGEX "/test_(swe|coupling)[^/]*\\.cc$")
endif()
add_executable(unit_tests ${UNIT_SOURCES})
target_link_libraries(unit_tests PRIVATE tsunamix_app GTest::gtest GTest::gmock)
target_compile_options(unit_tests PRIVATE -O2 -Wno-missing-braces)
target_compile_definitions(unit_tests PRIVATE
  TSUNAMIX_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TSUNAMIX_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
tsunamix_use_dealii(unit_tests)
gtest_discover_tests(unit_tests PROPERTIES LABELS quick DISCOVERY_TIMEOUT 60
  ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_WAIT_POLICY=PASSIVE")

# no library includes a layer above it (app -> coupling -> geometry -> sph, swe -> common)
add_test(NAME layers.includes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_layers.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(layers.includes PROPERTIES LABELS quick TIMEOUT 60)

# Long CLI tests (`ctest -L long`; not in scripts/test): the convergence and
# validation series that take more than a few minutes on an idle 2-core
# machine. None of the CLI tests is: cli.coupled_mode (about 3 min idle) and
# cli.validation_report_matches_runs (71 s of CPU) stay in the quick suite,
# the first because it is the coupled physics test, the second because the
# report must be redrawn from its archive in CI.
set(TSUNAMIX_LONG_CLI_TESTS)
file(GLOB CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:tsunamix> ${CMAKE_SOURCE_DIR}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set(label quick)
  set(timeout 900)
  if(name IN_LIST TSUNAMIX_LONG_CLI_TESTS)
    set(label long)
    set(timeout 3600)
  endif()
  # exit 77: skipped (what the test needs is not there, e.g. ../shared/data)
  set_tests_properties(cli.${name} PROPERTIES LABELS ${label} TIMEOUT ${timeout}
    SKIP_RETURN_CODE 77
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_WAIT_POLICY=PASSIVE")
endforeach()

# mpi/*.cc: GoogleTest tests run under mpirun at 1, 2 and 3 ranks (odd count
# oversubscribed on 2 cores).
file(GLOB MPI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/*.cc)
if(MPI_SOURCES)
  add_executable(mpi_tests ${MPI_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/unit/main.cc)
  target_link_libraries(mpi_tests PRIVATE tsunamix_sph GTest::gtest)
  target_compile_options(mpi_tests PRIVATE -O2)
  foreach(np 1 2 3)
    add_test(NAME mpi.np${np} COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root
      -np ${np} $<TARGET_FILE:mpi_tests>)
    set_tests_properties(mpi.np${np} PROPERTIES LABELS quick TIMEOUT 300
      ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
  endforeach()
endif()
