// Temporary: replaced by sdl_function.cpp (branch pov-functions).
#include "importers/pov/sdl_function.h"
namespace zs::pov {
std::variant<std::string, FunctionError> TranslateFunction(const FunctionDef &fn, const FunctionLookup &) {
    std::string s;
    for (const Token &t : fn.body) s += t.text + " ";
    return s;
}
}  // namespace zs::pov
