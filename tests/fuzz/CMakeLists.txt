# Fuzz harnesses of the loaders that read what a user writes: the scenario YAML, the sensor log of
# offline mode and the sensors.yaml beside it, the URDF and the MJCF generator's configuration. Each harness is one
# LLVMFuzzerTestOneInput; the default build links it with replay_main.cc and ctest replays the
# inputs of corpus/<name>/ (inputs that once failed); FORCESIM_FUZZ=ON links it with libFuzzer
# (scripts/fuzz.sh runs them).
set(FORCESIM_FUZZ_HARNESSES
  "scenario=forcesim::scenario_config"
  "sensor_log=forcesim::offline,forcesim::session"
  "sensor_description=forcesim::recording"
  "urdf=forcesim::estimator"
  "mjcf_options=forcesim::models_tools")
foreach(entry ${FORCESIM_FUZZ_HARNESSES})
  string(REPLACE "=" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 library)
  string(REPLACE "," ";" library "${library}")
  if(FORCESIM_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cc)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set(target fuzz_${name})
    # libFuzzer runs every input of the corpus once and stops
    add_test(NAME FuzzCorpus.${name} COMMAND ${target} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  else()
    add_executable(fuzz_${name}_replay fuzz_${name}.cc replay_main.cc)
    set(target fuzz_${name}_replay)
    add_test(NAME FuzzCorpus.${name} COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
  set_tests_properties(FuzzCorpus.${name} PROPERTIES LABELS fuzz TIMEOUT 60)
  target_link_libraries(${target} PRIVATE ${library} Eigen3::Eigen)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE FORCESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
