# libFuzzer targets of the readers (meshes, maps, saved analyses) and of the first pipeline steps: a project of its own, built
# with Clang (libFuzzer needs it), ASan and UBSan:
#   cmake -S test/Symmetry_axis_correspondence/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14
#   cmake --build build-fuzz && ctest --test-dir build-fuzz -L fuzz
# (scripts/run_fuzz.sh). Each test runs one target for SYMAXIS_FUZZ_SECONDS on a copy of its
# seed corpus (corpus/<target>/) in the build tree; a crash, leak, timeout or out-of-memory
# fails it and leaves the input in the build tree (fuzz/<target>/artifacts/).
cmake_minimum_required(VERSION 3.16)
project(Symmetry_axis_correspondence_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need Clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(SYMAXIS_FUZZ_SECONDS 60 CACHE STRING "seconds each fuzz test runs its target")
set(SYMAXIS_FUZZ_SEED 1 CACHE STRING "seed of libFuzzer's mutations (0: a new one each run)")
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE) # the flags are set below

find_program(SYMAXIS_CCACHE ccache)
if(SYMAXIS_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${SYMAXIS_CCACHE}")
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)
get_filename_component(SYMAXIS_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)

# the code as shipped (NDEBUG, as the Release build), optimised, with debug information for
# the reports; UB aborts so that libFuzzer records it
set(SYMAXIS_FUZZ_FLAGS -O1 -g -DNDEBUG -fno-omit-frame-pointer
    -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
function(symaxis_fuzz_flags name)
  target_include_directories(${name} PRIVATE ${SYMAXIS_ROOT}/include)
  target_link_libraries(${name} PRIVATE CGAL::CGAL Eigen3::Eigen TBB::tbb Threads::Threads)
  target_compile_definitions(${name} PRIVATE CGAL_EIGEN3_ENABLED CGAL_LINKED_WITH_TBB ${ARGN})
  target_compile_options(${name} PRIVATE ${SYMAXIS_FUZZ_FLAGS})
endfunction()
function(symaxis_fuzz_target name)
  add_executable(${name} ${ARGN})
  symaxis_fuzz_flags(${name})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

# the reader compiled once; one small target per format
add_library(symaxis_fuzz_reader OBJECT fuzz_read_input.cpp)
symaxis_fuzz_flags(symaxis_fuzz_reader)
foreach(format off obj ply stl)
  symaxis_fuzz_target(fuzz_read_${format} fuzz_read_format.cpp $<TARGET_OBJECTS:symaxis_fuzz_reader>)
  target_compile_definitions(fuzz_read_${format} PRIVATE SYMAXIS_FUZZ_FORMAT="${format}")
endforeach()
symaxis_fuzz_target(fuzz_surface_map fuzz_surface_map.cpp)
symaxis_fuzz_target(fuzz_pipeline fuzz_pipeline.cpp)
symaxis_fuzz_target(fuzz_read_analysis fuzz_read_analysis.cpp)

# Each target: its time, its largest input, its per-input timeout (seconds) and memory limit.
enable_testing()
set(SYMAXIS_FUZZ_TARGETS
  "fuzz_read_off 4096 10" "fuzz_read_obj 4096 10" "fuzz_read_ply 4096 10" "fuzz_read_stl 4096 10"
  "fuzz_surface_map 2048 10" "fuzz_pipeline 8192 30" "fuzz_read_analysis 262144 10")
foreach(entry IN LISTS SYMAXIS_FUZZ_TARGETS)
  separate_arguments(entry)
  list(GET entry 0 target)
  list(GET entry 1 max_len)
  list(GET entry 2 timeout)
  add_test(NAME ${target}
    COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}>
      -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/fuzz/${target}
      "-DARGS=-max_total_time=${SYMAXIS_FUZZ_SECONDS};-seed=${SYMAXIS_FUZZ_SEED};-max_len=${max_len};-timeout=${timeout};-rss_limit_mb=2048;-malloc_limit_mb=1024;-print_final_stats=1"
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  math(EXPR test_timeout "${SYMAXIS_FUZZ_SECONDS} * 2 + 120")
  set_tests_properties(${target} PROPERTIES LABELS fuzz TIMEOUT ${test_timeout})
endforeach()
