# gengrasp::core — algorithms only. It must not link or include VTK, OpenGL/OSMesa,
# MuJoCo, OpenCV (which links GL) or anything in render/, hardware/, app/.
# tests/CMakeLists.txt checks both facts (includes and the linked shared objects).
file(GLOB_RECURSE GENGRASP_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(gengrasp_core STATIC ${GENGRASP_CORE_SOURCES})
add_library(gengrasp::core ALIAS gengrasp_core)
target_include_directories(gengrasp_core PUBLIC ${GENGRASP_SOURCE_ROOT})
target_compile_definitions(gengrasp_core PUBLIC GENGRASP_VERSION="${PROJECT_VERSION}")
target_link_libraries(gengrasp_core
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE urdfdom::urdfdom_model assimp::assimp PkgConfig::FCL PkgConfig::PNG
          pcl_common pcl_features pcl_filters pcl_segmentation pcl_search pcl_kdtree
          pcl_sample_consensus pcl_octree)
gengrasp_target_defaults(gengrasp_core)

# Configure-time guard: nothing graphical or simulated may reach core's link line.
get_target_property(_core_libs gengrasp_core LINK_LIBRARIES)
foreach(_lib IN LISTS _core_libs)
  if(_lib MATCHES "(vtk|VTK|OpenGL|OSMesa|osmesa|GL::|mujoco|opencv|gengrasp_render|gengrasp_hardware|pcl_io|pcl_visualization)")
    message(FATAL_ERROR "core must not link ${_lib}")
  endif()
endforeach()
