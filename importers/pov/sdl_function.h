// POV-Ray `function { }` bodies, translated into the native expression language (core/expr) so
// that isosurfaces stay symbolic: the renderer evaluates them on intervals and duals, never as
// a table. User functions are inlined with their arguments; the internal functions of
// functions.inc (`function { internal(N) }`) expand into their formulas.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/model/material.h"
#include "importers/pov/sdl_lexer.h"

namespace zs::pov {

// A function as POV-Ray declares it: `function { body }` (parameters x, y, z) or
// `function(a, b, ...) { body }`. The parser has already replaced identifiers that name declared
// floats (and `Vec.x`-style components of declared vectors) by Number tokens; what is left are
// parameter names, x/y/z/pi, built-in and declared function names, numbers and operators.
struct FunctionDef {
    std::string name;                 // for messages ("" for an inline function)
    std::vector<std::string> params;  // {"x", "y", "z"} unless declared otherwise
    std::vector<Token> body;          // the tokens between the braces
    // `function { pattern { P } }` (a pattern function) or `function { pigment { P } }`: the
    // pigment P, read when the function is declared; body is then empty.
    std::shared_ptr<const PigmentDesc> pigment;
    bool pigmentFunction = false;  // pigment { } (its colour), else pattern { } (its value)
    std::vector<std::string> approximations;  // what reading the pigment approximated
    // The declared functions the body names, as they were where it was written (POV-Ray binds
    // them then: a macro's #local function stays the one its function means after the macro).
    std::map<std::string, std::shared_ptr<const FunctionDef>, std::less<>> captured;
};

struct FunctionError {
    Token where;  // the offending token (its file/line/column)
    std::string message;
};

// Finds a declared function by name (user or functions.inc); nullptr if there is none.
using FunctionLookup = std::function<const FunctionDef *(std::string_view name)>;

// Where pattern and pigment functions may be called (a function pattern's body): given the
// function and the name it is called by, the name the native expression calls it by
// (FunctionPatternDesc). Absent where they may not (isosurfaces).
using PatternFunctionCalls =
    std::function<std::string(const FunctionDef &fn, const std::string &name)>;

// The body as native expression text over x, y, z (core/expr/expr.h grammar), or the first
// error: an unknown name, a wrong argument count, a construct the native language cannot express
// (pattern and pigment functions, noise), or inlining deeper than a limit (recursion).
// maxText bounds the text of each inlined call (inlining can double it at every level).
std::variant<std::string, FunctionError> TranslateFunction(
    const FunctionDef &fn, const FunctionLookup &lookup, size_t maxText = size_t(8) << 20,
    const PatternFunctionCalls &patternCalls = {});

// A `function { }` pattern's body (or a parse-time call): translated with the pattern and pigment
// functions it calls recorded, each once, by the name the scene gives it (made unique where two
// functions of one name are called, as a macro's #local ones may be), and compiled. What reading
// those functions' pigments approximated is appended to `approximations`.
std::variant<std::shared_ptr<FunctionPatternDesc>, FunctionError> TranslateFunctionPattern(
    const FunctionDef &fn, const FunctionLookup &lookup, size_t maxText,
    std::vector<std::string> *approximations);

}  // namespace zs::pov
