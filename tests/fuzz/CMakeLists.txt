# The scene loader's fuzz target (scene_loader_fuzz.cpp), built two ways:
#   RFEM_FUZZ=ON (clang, preset "fuzz"): the libFuzzer executable scene_loader_fuzz;
#   tests on (any compiler): scene_loader_fuzz_replay, which ctest runs on the seed corpus
#   (scenes/*.toml, seeds/) and on regressions/, the inputs that once found a bug.
if(RFEM_FUZZ)
  add_executable(scene_loader_fuzz scene_loader_fuzz.cpp)
  target_link_libraries(scene_loader_fuzz PRIVATE rfem_scene rfem_warnings)  # not the whole solver
  target_link_options(scene_loader_fuzz PRIVATE -fsanitize=fuzzer)
endif()
if(RFEM_BUILD_TESTS)
  add_executable(scene_loader_fuzz_replay scene_loader_fuzz.cpp replay_main.cpp)
  target_link_libraries(scene_loader_fuzz_replay PRIVATE rfem_scene rfem_warnings)
  add_test(NAME SceneLoaderFuzz.ReplaysSeedsAndRegressions
           COMMAND scene_loader_fuzz_replay ${PROJECT_SOURCE_DIR}/scenes ${CMAKE_CURRENT_SOURCE_DIR}/seeds
                   ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
  set_tests_properties(SceneLoaderFuzz.ReplaysSeedsAndRegressions PROPERTIES LABELS unit)  # tests/CMakeLists.txt
endif()
