// The SDL reader's second floor: expressions. Floats, vectors, colours and strings with
// POV-Ray's operators, built-in functions, identifiers and macro calls (which the stream
// expands), and `function { }` bodies, read into FunctionDef for sdl_function.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "importers/pov/sdl_stream.h"

namespace zs::pov {

class ExprReader : public TokenStream {
  public:
    using TokenStream::TokenStream;

    Value ParseExpr();  // float / vector / colour / string
    Num ParseNum(std::string_view what);
    double ParseFloat(std::string_view what = "a float");
    // A float from a whole expression, comparisons, logic and ?: included (what POV-Ray reads
    // inside parentheses): directive conditions.
    double ParseCondition(std::string_view what);
    // A float inside < >, where '>' closes the list instead of comparing (poly, matrix).
    double ParseListFloat(std::string_view what);
    Vec3 ParseVector(std::string_view what = "a vector");
    Num ParseColor();  // after `color`, `rgb`..., or an expression
    std::string ParseString(std::string_view what = "a string");
    bool FloatFollows();  // the next tokens start a float expression
    bool ParseBool();     // optional boolean after a flag keyword
    // A float if one follows (`metallic`, `metallic 0.5`), else `absent`.
    double ParseOptionalFloat(double absent, const char *what);
    // Whether a string expression starts at `t`: a literal, a string function or a string
    // identifier.
    bool IsStringStart(const Token &t);
    std::shared_ptr<FunctionDef> ParseFunctionBody(std::vector<std::string> params, Token at);

  protected:
    // fn's pigment for `function { pattern { } }` or `function { pigment { } }`, from the brace
    // after kw to its close (the texture reader's), and what it approximates.
    virtual void ReadFunctionPigment(const Token &kw, FunctionDef &fn) = 0;
    // The scene's noise generator and number_of_waves as set so far, into the patterns that
    // leave them to the scene (a pattern function evaluated while the scene is read).
    virtual void ResolveSceneNoise(PatternDesc &) {}
    double ReadCondition(std::string_view what) final { return ParseCondition(what); }
    double ReadFloat(std::string_view what) final { return ParseFloat(what); }
    std::string ReadString(std::string_view what) final { return ParseString(what); }

  private:
    friend class ExprParser;
    std::vector<uint32_t> randStreams_;  // seed() streams, read by rand()
};

}  // namespace zs::pov
