# gengrasp::render — scene graph, VTK and OSMesa backends, image comparison.
file(GLOB_RECURSE GENGRASP_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(gengrasp_render STATIC ${GENGRASP_RENDER_SOURCES})
add_library(gengrasp::render ALIAS gengrasp_render)
target_link_libraries(gengrasp_render PUBLIC gengrasp::core PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(gengrasp_render PRIVATE ${OpenCV_INCLUDE_DIRS})
gengrasp_target_defaults(gengrasp_render)
