# design: everything that knows what a plowshare study is, and the design-study command.
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

add_subdirectory(report)
add_subdirectory(mixer)

file(GLOB DESIGN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(design STATIC ${DESIGN_SOURCES})
target_include_directories(design PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(design PUBLIC geometry dem design_report design_mixer PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_compile_definitions(design PUBLIC PLOWSHARE_VERSION_TEXT="${PROJECT_VERSION}")

add_executable(design-study ${CMAKE_CURRENT_SOURCE_DIR}/app/main.cpp)
target_link_libraries(design-study PRIVATE design CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(design-study PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
