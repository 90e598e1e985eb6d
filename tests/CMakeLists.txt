# One GoogleTest executable per room, mirroring the source tree.
# Tests whose name contains "Slow" are skipped by the sanitizer run (ctest -E Slow).
find_package(GTest REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)
include(GoogleTest)

function(plowshare_room_tests room)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${room}_tests ${sources})
  target_link_libraries(${room}_tests PRIVATE ${room} GTest::gtest_main ${ARGN})
  target_compile_definitions(${room}_tests PRIVATE
    PLOWSHARE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PLOWSHARE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # A test that runs the engine on more than one thread lives in a suite whose name ends in
  # "Threaded" and takes both cores: beside another test, its OpenMP barriers spin against a
  # descheduled partner, and one such test took 424 s under `ctest -j 2` against 7 s alone.
  # Every other test gets one OpenMP thread, so a "0: all cores" setting cannot start a second.
  gtest_discover_tests(${room}_tests
    TEST_FILTER "*Threaded.*"
    TEST_LIST ${room}_threaded_tests
    PROPERTIES LABELS ${room} PROCESSORS 2
    DISCOVERY_TIMEOUT 60)
  gtest_discover_tests(${room}_tests
    TEST_FILTER "-*Threaded.*"
    TEST_LIST ${room}_one_thread_tests
    PROPERTIES LABELS ${room} ENVIRONMENT OMP_NUM_THREADS=1
    DISCOVERY_TIMEOUT 60)
endfunction()

plowshare_room_tests(geometry)
plowshare_room_tests(dem)
plowshare_room_tests(design nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
# The design tests run the real command line (bad input, faults, an interrupted study).
add_dependencies(design_tests design-study)
