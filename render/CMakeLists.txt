# gengrasp::render — scene graph, VTK and OSMesa backends, image comparison.
file(GLOB_RECURSE GENGRASP_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
# The VTK window is a library of its own (viewer/), so that this one links no VTK.
list(FILTER GENGRASP_RENDER_SOURCES EXCLUDE REGEX "/render/viewer/")
add_library(gengrasp_render STATIC ${GENGRASP_RENDER_SOURCES})
add_library(gengrasp::render ALIAS gengrasp_render)
target_link_libraries(gengrasp_render PUBLIC gengrasp::core PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
target_include_directories(gengrasp_render PRIVATE ${OpenCV_INCLUDE_DIRS})
gengrasp_target_defaults(gengrasp_render)

# OSMesa backend: headers only. libOSMesa is opened with dlopen(RTLD_LOCAL) at
# run time and every gl* function taken from OSMesaGetProcAddress, because its
# gl* symbols collide with those of the libGL that VTK links. Never link
# OSMesa or GL here (render/osmesa/osmesa_library.h).
pkg_check_modules(OSMESA REQUIRED osmesa)
target_include_directories(gengrasp_render PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(gengrasp_render PRIVATE ${CMAKE_DL_LIBS})
get_target_property(_render_libs gengrasp_render LINK_LIBRARIES)
foreach(_lib IN LISTS _render_libs)
  if(_lib MATCHES "(OSMesa|osmesa|^GL$|OpenGL|libGL)")
    message(FATAL_ERROR "gengrasp_render must not link ${_lib}: libOSMesa is loaded with dlopen")
  endif()
endforeach()

# The fuzz build (make fuzz) needs the readers only, not the window.
if(NOT GENGRASP_FUZZ)
  add_subdirectory(viewer)
endif()
