#include "core/model/material.h"

#include "core/expr/expr.h"

namespace zs {

std::vector<std::string> FunctionPatternNames(const FunctionPatternDesc &f) {
    std::vector<std::string> names;
    for (const FunctionPatternDesc::Called &c : f.functions) {
        if (!c.pigment) {
            names.push_back(c.name);
            continue;
        }
        for (const char *member : kPigmentFunctionMembers) names.push_back(c.name + "." + member);
    }
    return names;
}

std::optional<std::string> CompileFunctionPattern(FunctionPatternDesc &f) {
    auto parsed = ParseExpression(f.expression, {}, FunctionPatternNames(f));
    if (auto *err = std::get_if<ExprError>(&parsed)) {
        return "at offset " + std::to_string(err->offset) + ": " + err->message;
    }
    f.program = std::make_shared<const ExprProgram>(std::move(std::get<ExprProgram>(parsed)));
    return std::nullopt;
}

}  // namespace zs
