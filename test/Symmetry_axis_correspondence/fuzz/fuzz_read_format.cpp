// The target of one format: the bytes read as a file of extension SYMAXIS_FUZZ_FORMAT.
#include <cstddef>
#include <cstdint>

int symaxis_fuzz_read_input(const std::uint8_t* data, std::size_t size, const char* ext);

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  return symaxis_fuzz_read_input(data, size, SYMAXIS_FUZZ_FORMAT);
}
