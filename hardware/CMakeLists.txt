# gengrasp::hardware — hand drivers, cameras, the approval gate and its audit log,
# and the simulated world (MuJoCo, only here: core never sees it).
file(GLOB_RECURSE GENGRASP_HARDWARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(gengrasp_hardware STATIC ${GENGRASP_HARDWARE_SOURCES})
add_library(gengrasp::hardware ALIAS gengrasp_hardware)
find_package(mujoco REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
target_link_libraries(gengrasp_hardware PUBLIC gengrasp::core PRIVATE mujoco::mujoco assimp::assimp OpenSSL::Crypto)
gengrasp_target_defaults(gengrasp_hardware)
# Scenes name third-party meshes as "shared:REL" (hardware/sim/objects/scene.cc): by default under the
# data folder this build was configured with (GENGRASP_SHARED_DIR overrides it when run).
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/sim/objects/scene.cc APPEND PROPERTY
             COMPILE_DEFINITIONS GENGRASP_DEFAULT_SHARED_DIR="${GENGRASP_SHARED_DIR}")
