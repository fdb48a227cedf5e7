// A program with one deliberate defect per mode, built like landsite (same sanitizer flags), so
// that cli_tests can check that a sanitizer report exits with its own code and not with 1, the
// code of landsite's "overlap" verdict (FORMATS.md).
//   sanitizer_probe leak        a block that is never freed (LeakSanitizer, at exit)
//   sanitizer_probe overflow    signed integer overflow (UBSan)
//   sanitizer_probe heap        a read past the end of a heap block (AddressSanitizer)

#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace {

// volatile: the defects must happen at run time, not be folded away by the optimiser.
volatile int g_sink = 0;
void* volatile g_kept = nullptr;

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return 3;
  if (std::strcmp(argv[1], "leak") == 0) {
    g_kept = std::malloc(64);
    g_kept = nullptr;  // the only pointer to the block is gone
    return 0;
  }
  if (std::strcmp(argv[1], "overflow") == 0) {
    volatile int big = INT_MAX;
    g_sink = big + g_sink + 1;
    return 0;
  }
  if (std::strcmp(argv[1], "heap") == 0) {
    volatile char* block = static_cast<volatile char*>(std::malloc(8));
    g_sink = block[8 + g_sink];
    std::free(const_cast<char*>(block));
    return 0;
  }
  return 3;
}
