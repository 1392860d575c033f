# The symaxis command-line program: the package's main example.
add_executable(symaxis symaxis.cpp)
target_link_libraries(symaxis PRIVATE CGAL::Symmetry_axis_correspondence)
install(TARGETS symaxis RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
