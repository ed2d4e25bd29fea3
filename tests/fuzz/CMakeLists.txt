# libFuzzer targets for every parser (issue 19): `make fuzz` builds them with clang
# (-DGENGRASP_FUZZ=ON, AddressSanitizer and UndefinedBehaviorSanitizer) and runs each for a
# bounded time (tests/fuzz/run_fuzz.sh).
file(GLOB _fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cc)
foreach(_src IN LISTS _fuzz_sources)
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE gengrasp::hardware)
  target_compile_definitions(${_name} PRIVATE
    GENGRASP_FUZZ_HAND="${CMAKE_SOURCE_DIR}/assets/hands/five_finger/five_finger.urdf")
  target_link_options(${_name} PRIVATE -fsanitize=fuzzer)
endforeach()
# The pictures' reader of GRASPS.json lives in render.
target_link_libraries(fuzz_candidates PRIVATE gengrasp::render)
