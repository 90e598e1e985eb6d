# design/mixer: the full plough mixer's measures (the Lacey mixing index of the paper's eqs.
# 5-10 first; the mixer scenario and its run follow).
file(GLOB MIXER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(design_mixer STATIC ${MIXER_SOURCES})
target_include_directories(design_mixer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(design_mixer PUBLIC dem)
