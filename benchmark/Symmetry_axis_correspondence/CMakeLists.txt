# Benchmark drivers, always built optimised (they measure time).
add_executable(benchmark_foundation Performance/benchmark_foundation.cpp)
target_link_libraries(benchmark_foundation PRIVATE CGAL::Symmetry_axis_correspondence)
target_compile_options(benchmark_foundation PRIVATE $<$<NOT:$<CONFIG:Release>>:-O3>)
target_compile_definitions(benchmark_foundation PRIVATE NDEBUG
  SYMAXIS_DEFAULT_DATA_DIR="${SYMAXIS_DATA_DIR}")

# Axis descriptors and cyclic-DTW alignment (issue 6).
add_executable(benchmark_alignment Performance/benchmark_alignment.cpp)
target_link_libraries(benchmark_alignment PRIVATE CGAL::Symmetry_axis_correspondence)
target_compile_options(benchmark_alignment PRIVATE $<$<NOT:$<CONFIG:Release>>:-O3>)
target_compile_definitions(benchmark_alignment PRIVATE NDEBUG
  SYMAXIS_DEFAULT_DATA_DIR="${SYMAXIS_DATA_DIR}")
