# A tiny project that uses the installed package, as a user's project would.
cmake_minimum_required(VERSION 3.16)
project(symaxis_consumer LANGUAGES CXX)
find_package(Symmetry_axis_correspondence REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE CGAL::Symmetry_axis_correspondence)
