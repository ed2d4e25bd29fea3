# gengrasp::viewer — the interactive backend, in two parts:
#   gengrasp_viewer (static, no VTK): render::Viewer, its keys, picks and the
#     candidate review; it opens the window plugin with dlopen at run time;
#   gengrasp_viewer_vtk (MODULE libgengrasp_viewer_vtk.so): the window, VTK
#     through PCL's visualiser (pcl_visualization, Debian's libpcl-dev with VTK 9).
# Only vtk/*.cc include PCL visualisation or VTK headers, and only the plugin
# links them: commands that open no window load none of it (0.3 s per start).
file(GLOB GENGRASP_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(gengrasp_viewer STATIC ${GENGRASP_VIEWER_SOURCES})
add_library(gengrasp::viewer ALIAS gengrasp_viewer)
target_link_libraries(gengrasp_viewer PUBLIC gengrasp::render PRIVATE ${CMAKE_DL_LIBS})
gengrasp_target_defaults(gengrasp_viewer)

find_package(PCL 1.12 REQUIRED COMPONENTS visualization)
file(GLOB GENGRASP_VIEWER_VTK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vtk/*.cc)
add_library(gengrasp_viewer_vtk MODULE ${GENGRASP_VIEWER_VTK_SOURCES})
# Beside the gengrasp program, where the viewer looks first.
set_target_properties(gengrasp_viewer_vtk PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/app
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(gengrasp_viewer_vtk PRIVATE ${GENGRASP_SOURCE_ROOT})
target_include_directories(gengrasp_viewer_vtk SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(gengrasp_viewer_vtk PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(gengrasp_viewer_vtk PRIVATE Eigen3::Eigen ${PCL_VISUALIZATION_LIBRARIES})
gengrasp_target_defaults(gengrasp_viewer_vtk)
get_target_property(_viewer_libs gengrasp_viewer_vtk LINK_LIBRARIES)
foreach(_lib IN LISTS _viewer_libs)
  if(_lib MATCHES "(OSMesa|osmesa|gengrasp_)")
    message(FATAL_ERROR "the window plugin must not link ${_lib}")
  endif()
endforeach()

# Built with whatever uses the viewer; found there by its path when not beside the program.
add_dependencies(gengrasp_viewer gengrasp_viewer_vtk)
target_compile_definitions(gengrasp_viewer PRIVATE
  GENGRASP_VIEWER_PLUGIN_PATH="$<TARGET_FILE:gengrasp_viewer_vtk>")
