// libFuzzer target: the POV-Ray SDL importer (lexer, directives, macros, expressions, scene
// builder). Property: any text either imports or throws SceneError; nothing crashes, leaks or
// runs unbounded (the token, loop, macro and nesting limits are lowered so that one input takes
// milliseconds).
#include <cstdint>
#include <string_view>

#include "importers/pov/pov_importer.h"

using namespace zs;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (size > 64 * 1024) return -1;
    std::string_view text(reinterpret_cast<const char *>(data), size);
    PovImportOptions opt;
    opt.maxTokens = 200'000;
    opt.maxLoopIterations = 10'000;
    opt.maxMacroDepth = 50;
    opt.maxIncludeDepth = 8;
    // The CLI parses on a 512 MB stack (cli/main.cpp); this runs on the fuzzer's 8 MB main thread,
    // where 1000 levels of directives nested in directives take 8-16 MB under ASan.
    opt.maxNesting = 200;
    opt.skipUnsupported = (size % 2) == 1;
    opt.debugOut = [](const std::string &) {};
    try {
        // Named inside POV-Ray's scene folder so that #include finds the standard includes.
        PovImportResult r = ParsePovScene(text, "/usr/share/povray-3.7/scenes/fuzz.pov", opt);
        (void)r;
    } catch (const SceneError &) {
    }
    return 0;
}
