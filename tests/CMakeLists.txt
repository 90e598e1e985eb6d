# One GoogleTest executable per room, mirroring the source tree.
# Tests labelled "slow" are skipped by the sanitizer run (ctest -LE slow).
find_package(GTest REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)
include(GoogleTest)

function(plowshare_room_tests room)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${room}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${room}_tests ${sources})
  target_link_libraries(${room}_tests PRIVATE ${room} GTest::gtest_main ${ARGN})
  target_compile_definitions(${room}_tests PRIVATE
    PLOWSHARE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PLOWSHARE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${room}_tests
    PROPERTIES LABELS ${room}
    DISCOVERY_TIMEOUT 60)
endfunction()

plowshare_room_tests(geometry)
plowshare_room_tests(dem)
plowshare_room_tests(design nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
