// Writes every entry of bad_inputs.h to a folder, with a manifest.tsv of one line per file:
// name, the expected problem ("none" for the files that must read fine) and the message
// fragment. The robustness benchmark runs `symaxis info/axes/map` on them (exit 2 expected on
// the bad ones); the fuzz seed corpora are made of them.
//   symaxis_write_bad_inputs DIR
#include "bad_inputs.h"

#include <filesystem>
#include <fstream>
#include <iostream>

int main(int argc, char** argv)
{
  if (argc != 2) {
    std::cerr << "usage: " << argv[0] << " DIR\n";
    return 1;
  }
  const std::filesystem::path dir = argv[1];
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  std::ofstream manifest(dir / "manifest.tsv");
  manifest << "file\tproblem\tmessage\n";
  for (const auto& b : symaxis_bad_inputs::bad_inputs()) {
    std::ofstream out(dir / b.name, std::ios::binary | std::ios::trunc);
    out.write(b.bytes.data(), std::streamsize(b.bytes.size()));
    manifest << b.name << '\t' << (b.problem ? CGAL::Symmetry_axis_correspondence::to_string(*b.problem) : "none")
             << '\t' << b.message << '\n';
    if (!out) {
      std::cerr << "cannot write " << (dir / b.name).string() << "\n";
      return 1;
    }
  }
  if (!manifest) {
    std::cerr << "cannot write " << (dir / "manifest.tsv").string() << "\n";
    return 1;
  }
  std::cout << symaxis_bad_inputs::bad_inputs().size() << " files written to " << dir.string() << "\n";
  return 0;
}
