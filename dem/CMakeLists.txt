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
# No errno from sqrt: the hot loop needs no error path behind every square root. No trapping
# math: the batch contact kernel's selects compute both sides of a branch (a division among
# them), which GCC otherwise refuses to do without AVX-512's masks; with AVX2 alone the kernel
# stayed scalar (the engine signals no floating-point exceptions, and the values are the same).
# No contraction into fused multiply-adds: the batch contact kernel (SIMD) and the scalar one then
# give the same bits, and results do not depend on the instruction set (no reassociation, no
# fast-math). The engine is built for the machine that builds it (native), where the batch kernel
# runs four contacts per 256-bit instruction with AVX-512 or AVX2; set PLOWSHARE_DEM_ARCH (e.g.
# x86-64-v2) to build for others. The sanitizer (Debug) build takes the same -march, so that the
# SIMD paths of the pair passes, which only such a build selects, run under the sanitizers too.
set(PLOWSHARE_DEM_ARCH "native" CACHE STRING "-march of the engine's builds")
target_compile_options(dem PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off
                       $<$<CONFIG:Release>:-O3> -march=${PLOWSHARE_DEM_ARCH})
