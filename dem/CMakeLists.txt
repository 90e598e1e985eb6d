# dem: the discrete element engine. It knows nothing of plowshares, CGAL or study files.
# FindHDF5 probes its wrapper with a C test program.
enable_language(C)
find_package(HDF5 REQUIRED COMPONENTS C)

file(GLOB DEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(dem STATIC ${DEM_SOURCES})
target_include_directories(dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Public so that tests can read the files back with the same C API.
target_include_directories(dem SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(dem PUBLIC OpenMP::OpenMP_CXX PRIVATE ${HDF5_LIBRARIES} Eigen3::Eigen)
# No errno from sqrt: the hot loop needs no error path behind every square root (results
# are unchanged: no reassociation, no fast-math).
target_compile_options(dem PRIVATE -fno-math-errno $<$<CONFIG:Release>:-O3 -march=x86-64-v2>)
