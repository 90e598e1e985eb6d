# geometry: parametric shapes, mesh checks and mesh I/O. CGAL and assimp stay private here.
find_package(CGAL REQUIRED)
find_package(assimp REQUIRED)

file(GLOB GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(geometry STATIC ${GEOMETRY_SOURCES})
target_include_directories(geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(geometry PRIVATE CGAL::CGAL assimp::assimp)
