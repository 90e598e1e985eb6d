# design/report: the study's report (report.html), drawn from the files a study leaves in its
# output folder (study.json, ranking.csv, runs/<design>.h5). Plots are our own small SVG
# writers: one self-contained file, no network, no JavaScript, nothing to install to view it.
file(GLOB REPORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(design_report STATIC ${REPORT_SOURCES})
target_include_directories(design_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(design_report PUBLIC dem PRIVATE nlohmann_json::nlohmann_json)
