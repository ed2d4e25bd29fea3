find_package(GTest REQUIRED)
include(GoogleTest)

# Under the sanitizers, third-party graphics libraries' own allocations are not reported (lsan.supp).
# The windowed viewer tests (VTK on GLX under Xvfb) run without leak checking:
# Mesa's GLX driver keeps blocks whose allocation stacks cannot be unwound, so
# no suppression can name them; AddressSanitizer and UBSan still check them.
set(GENGRASP_TEST_ENV "GENGRASP_TESTING=1")
set(GENGRASP_WINDOW_TEST_ENV "GENGRASP_TESTING=1")
if(GENGRASP_SANITIZE)
  set(GENGRASP_TEST_ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
  set(GENGRASP_WINDOW_TEST_ENV "ASAN_OPTIONS=detect_leaks=0")
endif()
# Tests approve with a key of their own, not the user's (~/.config/gengrasp/approval.key).
list(APPEND GENGRASP_TEST_ENV "GENGRASP_APPROVAL_KEY=${CMAKE_BINARY_DIR}/test-approval.key")
list(APPEND GENGRASP_WINDOW_TEST_ENV "GENGRASP_APPROVAL_KEY=${CMAKE_BINARY_DIR}/test-approval.key")

set(GENGRASP_TEST_DEFS
  GENGRASP_SOURCE_DIR="${GENGRASP_SOURCE_ROOT}"
  GENGRASP_SHARED_DIR="${GENGRASP_SHARED_DIR}")

# One unit-test program per folder of tests/unit (common, hand, cloud, ...), its subfolders
# mirroring the source's (hardware/gate, hardware/bridge, ...). The folders that
# test core (as core's folders are named) link core alone, so they cannot lean on MuJoCo, VTK or
# GL, as core cannot; the others link what they test.
set(GENGRASP_CORE_TEST_AREAS cloud common density experiment geometry hand inference learning)
file(GLOB _unit_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(_dir IN LISTS _unit_dirs)
  if(IS_DIRECTORY ${_dir})
    get_filename_component(_area ${_dir} NAME)
    file(GLOB_RECURSE _srcs CONFIGURE_DEPENDS ${_dir}/*.cc)
    if(_srcs)
      add_executable(gengrasp_${_area}_tests ${_srcs})
      if(_area IN_LIST GENGRASP_CORE_TEST_AREAS)
        target_link_libraries(gengrasp_${_area}_tests PRIVATE gengrasp::core GTest::gtest GTest::gtest_main)
      else()
        target_link_libraries(gengrasp_${_area}_tests PRIVATE gengrasp::core gengrasp::render
                              gengrasp::hardware GTest::gtest GTest::gtest_main)
      endif()
      target_compile_definitions(gengrasp_${_area}_tests PRIVATE ${GENGRASP_TEST_DEFS})
      gengrasp_target_defaults(gengrasp_${_area}_tests)
      set(_env "${GENGRASP_TEST_ENV}")
      if(_area STREQUAL "viewer")
        set(_env "${GENGRASP_WINDOW_TEST_ENV}")
      endif()
      gtest_discover_tests(gengrasp_${_area}_tests TEST_PREFIX "${_area}." DISCOVERY_TIMEOUT 60
                           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                           PROPERTIES ENVIRONMENT "${_env}")
    endif()
  endif()
endforeach()

# The viewer's tests open VTK windows (under their own Xvfb): they link the viewer too.
if(TARGET gengrasp_viewer_tests)
  target_link_libraries(gengrasp_viewer_tests PRIVATE gengrasp::viewer)
endif()

# core stays free of graphics and simulation: a program linked with core alone
# must not load VTK, GL, OSMesa, MuJoCo or OpenCV, and core's sources must not include them.
add_executable(gengrasp_core_only core_only_main.cc)
target_link_libraries(gengrasp_core_only PRIVATE gengrasp::core)
add_test(NAME deps.core_links_no_graphics
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_core_deps.sh
                 $<TARGET_FILE:gengrasp_core_only> ${GENGRASP_SOURCE_ROOT}/core)

# End-to-end tests run the real program.
file(GLOB _e2e CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*.sh)
foreach(_script IN LISTS _e2e)
  get_filename_component(_name ${_script} NAME_WE)
  add_test(NAME e2e.${_name}
           COMMAND bash ${_script} $<TARGET_FILE:gengrasp> ${GENGRASP_SOURCE_ROOT} ${GENGRASP_SHARED_DIR})
  # Exit 77: skipped, with the reason printed (third-party data or Xvfb absent).
  set_tests_properties(e2e.${_name} PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 ENVIRONMENT "${GENGRASP_TEST_ENV}")
endforeach()
# Skipped (exit 77) where Xvfb is not installed.
if(TEST e2e.view_cli)
  set_tests_properties(e2e.view_cli PROPERTIES ENVIRONMENT "${GENGRASP_WINDOW_TEST_ENV}")
endif()

add_subdirectory(bench)
