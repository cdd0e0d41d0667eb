// Must NOT compile: the planning layer includes the io layer above it. The test
// layering_refuses_upward_include builds this file with planning's include folders and passes only
// when the compiler cannot find the header (core/CMakeLists.txt: the layers).
#include "io/ArmScenario.h"

int upwardIncludeProbe() { return 0; }
