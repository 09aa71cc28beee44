// libFuzzer target for one reader, chosen at build time: -DMHBS_FUZZ_READER=<reader> (readers.hpp).
// Built and run by scripts/fuzz.sh with clang -fsanitize=fuzzer,address,undefined.
#include "readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    (void)mhbs_fuzz::run_reader(MHBS_FUZZ_READER, std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
