// Uses the installed headers: classifies a tetrahedron.
#include <CGAL/Symmetry_axis_correspondence/Mesh_classification.h>
#include <CGAL/Symmetry_axis_correspondence/parameters.h>

#include <array>
#include <iostream>
#include <vector>

int main()
{
  namespace SAC = CGAL::Symmetry_axis_correspondence;
  const std::vector<std::array<std::size_t, 3>> tetrahedron = {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {2, 3, 0}};
  const SAC::Mesh_classification c = SAC::classify_triangle_soup(4, tetrahedron);
  const auto np = SAC::parameters::number_of_work_vertices(std::size_t(500));
  (void)np;
  std::cout << "genus " << c.genus << "\n";
  return c.is_closed_genus_zero_manifold() ? 0 : 1;
}
