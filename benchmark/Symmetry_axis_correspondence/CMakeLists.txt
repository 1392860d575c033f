# Benchmark drivers, always built optimised (they measure time).
add_executable(benchmark_foundation Performance/benchmark_foundation.cpp)
target_link_libraries(benchmark_foundation PRIVATE CGAL::Symmetry_axis_correspondence)
target_compile_options(benchmark_foundation PRIVATE $<$<NOT:$<CONFIG:Release>>:-O3>)
target_compile_definitions(benchmark_foundation PRIVATE NDEBUG
  SYMAXIS_DEFAULT_DATA_DIR="${SYMAXIS_DATA_DIR}")

# Axis descriptors and cyclic-DTW alignment.
add_executable(benchmark_alignment Performance/benchmark_alignment.cpp)
target_link_libraries(benchmark_alignment PRIVATE CGAL::Symmetry_axis_correspondence)
target_compile_options(benchmark_alignment PRIVATE $<$<NOT:$<CONFIG:Release>>:-O3>)
target_compile_definitions(benchmark_alignment PRIVATE NDEBUG
  SYMAXIS_DEFAULT_DATA_DIR="${SYMAXIS_DATA_DIR}")

# The symmetry-axis method end to end, and the reuse of a surface's analysis.
add_executable(benchmark_map Performance/benchmark_map.cpp)
target_link_libraries(benchmark_map PRIVATE CGAL::Symmetry_axis_correspondence)
target_compile_options(benchmark_map PRIVATE $<$<NOT:$<CONFIG:Release>>:-O3>)
target_compile_definitions(benchmark_map PRIVATE NDEBUG
  SYMAXIS_DEFAULT_DATA_DIR="${SYMAXIS_DATA_DIR}")

# Intrinsic symmetry axes: time of each step on 10k-vertex work meshes.
add_executable(benchmark_intrinsic Performance/benchmark_intrinsic.cpp)
target_link_libraries(benchmark_intrinsic PRIVATE CGAL::Symmetry_axis_correspondence)
target_compile_options(benchmark_intrinsic PRIVATE $<$<NOT:$<CONFIG:Release>>:-O3>)
target_compile_definitions(benchmark_intrinsic PRIVATE NDEBUG
  SYMAXIS_DEFAULT_DATA_DIR="${SYMAXIS_DATA_DIR}")

# The genus-zero wrap of soups against CGAL's alpha_wrap_3.
add_executable(benchmark_wrap Quality/benchmark_wrap.cpp)
target_link_libraries(benchmark_wrap PRIVATE CGAL::Symmetry_axis_correspondence)
target_compile_options(benchmark_wrap PRIVATE $<$<NOT:$<CONFIG:Release>>:-O3>)
target_compile_definitions(benchmark_wrap PRIVATE NDEBUG)
