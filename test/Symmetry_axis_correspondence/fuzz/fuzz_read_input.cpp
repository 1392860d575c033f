// read_input() on any bytes: it must return a valid mesh or throw Input_error, within the time
// and memory limits. Compiled once; each format's target (fuzz_read_format.cpp) calls it.
#include "fuzz_support.h"

int symaxis_fuzz_read_input(const std::uint8_t* data, std::size_t size, const char* ext)
{
  symaxis_fuzz::Mesh mesh;
  symaxis_fuzz::read(data, size, ext, mesh);
  return 0;
}
