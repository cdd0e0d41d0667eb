// libFuzzer's entry point for one target (VARIPLAN_FUZZ_TARGET, set per executable by
// tests/fuzz/CMakeLists.txt). A PropertyViolation or any unexpected exception is a finding: it is
// printed and the process aborts, so libFuzzer saves the input as a crash.

#include "FuzzTargets.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
    // --help texts of the command-line target would flood the fuzzer's log.
    if (!std::freopen("/dev/null", "w", stdout)) std::perror("freopen");
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const unsigned char* data, std::size_t size)
{
    try {
        variplan::fuzz::VARIPLAN_FUZZ_TARGET(std::string_view(reinterpret_cast<const char*>(data), size));
    } catch (const std::exception& e) {
        std::cerr << "fuzz finding: " << e.what() << "\n";
        std::abort();
    } catch (...) {
        std::cerr << "fuzz finding: a non-standard exception\n";
        std::abort();
    }
    return 0;
}
