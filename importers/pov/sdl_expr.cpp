// POV-Ray expressions evaluated at parse time: floats, vectors and colours (one 5-component
// type with POV-Ray's promotion of floats), strings, arrays, and the built-in functions scenes
// use. Precedence, lowest first: ?: | & (relational) (+ -) (* /) (unary - + !) (.member).
#include "importers/pov/sdl_expr.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/expr/expr.h"
#include "core/format.h"
#include "core/math/srgb.h"
#include "core/render/pattern.h"

namespace zs::pov {

namespace {

constexpr double kPi = 3.1415926535897932384626;

// The component a member name selects (.x .y .z .t .u .v .red .green .blue .filter .transmit),
// or -1.
int MemberIndex(std::string_view name) {
    static const std::pair<const char *, int> kMembers[] = {
        {"x", 0},   {"y", 1},     {"z", 2},    {"t", 3},      {"u", 0},       {"v", 1},
        {"red", 0}, {"green", 1}, {"blue", 2}, {"filter", 3}, {"transmit", 4}};
    for (auto &[member, i] : kMembers)
        if (name == member) return i;
    return -1;
}

Vec3 RotateXYZ(Vec3 p, Vec3 deg) {
    double a = deg.x * kPi / 180, b = deg.y * kPi / 180, c = deg.z * kPi / 180;
    // x, then y, then z (POV-Ray's order); left-handed rotations as POV-Ray computes them.
    p = {p.x, p.y * std::cos(a) - p.z * std::sin(a), p.y * std::sin(a) + p.z * std::cos(a)};
    p = {p.x * std::cos(b) + p.z * std::sin(b), p.y, -p.x * std::sin(b) + p.z * std::cos(b)};
    p = {p.x * std::cos(c) - p.y * std::sin(c), p.x * std::sin(c) + p.y * std::cos(c), p.z};
    return p;
}

}  // namespace

// The expression parser proper; a friend of ExprReader for its token stream.
class ExprParser {
  public:
    explicit ExprParser(ExprReader &p) : p_(p) {}

    // What POV-Ray's Parse_Float and Parse_Vector read (Parse_Rel_Factor): sums of products,
    // no comparison, logic or ?: outside parentheses. So `box { <a> <b> }` is two vectors.
    Value Additive() { return Add(); }
    // One primary and nothing after it: strings (POV-Ray has no string operators), read
    // without looking past their end.
    Value PrimaryOnly() { return Primary(); }

    Value Ternary() {
        Value c = Or();
        if (!p_.AcceptPunct("?")) return c;
        Token at = Last();
        Value a = Ternary();
        p_.ExpectPunct(":", "in a ? : expression");
        Value b = Ternary();
        return Truth(Float(c, at)) ? a : b;
    }

  private:
    Token Last() { return p_.Peek(); }
    static bool Truth(double v) { return std::fabs(v) > 1e-10; }

    Num AsNum(const Value &v, const Token &at) {
        if (v.Kind() != VKind::Num)
            p_.Fail(at, std::string("expected a number, got ") + v.KindName());
        return std::get<Num>(v.d);
    }
    double Float(const Value &v, const Token &at) { return AsNum(v, at).c[0]; }

    // POV-Ray's logic works on floats (true: |v| > 1e-10) and gives 1 or 0.
    Value Or() {
        return LeftAssoc(&ExprParser::And, "|", "|",
                         [this](const Value &x, const Value &y, const Token &t) {
                             return Num::Float(Truth(Float(x, t)) || Truth(Float(y, t)) ? 1 : 0);
                         });
    }
    Value And() {
        return LeftAssoc(&ExprParser::Rel, "&", "&",
                         [this](const Value &x, const Value &y, const Token &t) {
                             return Num::Float(Truth(Float(x, t)) && Truth(Float(y, t)) ? 1 : 0);
                         });
    }
    Value Rel() {
        Value a = Add();
        while (true) {
            Token t = p_.Peek();
            if (!(t.IsPunct("<") || t.IsPunct("<=") || t.IsPunct("=") || t.IsPunct("!=") ||
                  t.IsPunct(">") || t.IsPunct(">=")))
                return a;
            p_.Next();
            Value b = Add();
            double x = Float(a, t), y = Float(b, t);
            // POV-Ray's tolerance (EPSILON 1e-10) for =, !=, <= and >=; < and > are exact.
            constexpr double eps = 1e-10;
            bool r = t.text == "<"    ? x < y
                     : t.text == "<=" ? x <= y + eps
                     : t.text == "="  ? std::fabs(x - y) < eps
                     : t.text == "!=" ? std::fabs(x - y) > eps
                     : t.text == ">"  ? x > y
                                      : x >= y - eps;
            a = Value{Num::Float(r ? 1 : 0)};
        }
    }
    static Num Combine(const Num &a, const Num &b, char op) {
        Num r;
        r.n = std::max(a.n, b.n);
        r.color = a.color || b.color;
        if (r.color) r.n = 5;
        for (int i = 0; i < 5; ++i) {
            double x = a.n == 1 ? a.c[0] : a.c[i], y = b.n == 1 ? b.c[0] : b.c[i];
            r.c[i] = op == '+' ? x + y : op == '-' ? x - y : op == '*' ? x * y : x / y;
        }
        return r;
    }
    // A left-associative level: next (op next)*, op one of the two, folded by `combine`.
    template <class Next, class Combine>
    Value LeftAssoc(Next next, std::string_view op1, std::string_view op2, Combine combine) {
        Value a = (this->*next)();
        while (true) {
            Token t = p_.Peek();
            if (!t.IsPunct(op1) && !t.IsPunct(op2)) return a;
            p_.Next();
            Value b = (this->*next)();
            a = Value{combine(a, b, t)};
        }
    }
    Num Arith(const Value &x, const Value &y, const Token &t) {
        return Combine(AsNum(x, t), AsNum(y, t), t.text[0]);
    }
    Value Add() {
        return LeftAssoc(
            &ExprParser::Mul, "+", "-",
            [this](const Value &x, const Value &y, const Token &t) { return Arith(x, y, t); });
    }
    Value Mul() {
        return LeftAssoc(
            &ExprParser::Unary, "*", "/",
            [this](const Value &x, const Value &y, const Token &t) { return Arith(x, y, t); });
    }
    Value Unary() {
        Token t = p_.Peek();
        TokenStream::Nest guard(p_, t);  // `- - - - x` recurses too
        if (t.IsPunct("-") || t.IsPunct("+") || t.IsPunct("!")) {
            p_.Next();
            Value v = Unary();
            Num n = AsNum(v, t);
            if (t.text == "-")
                for (double &c : n.c) c = -c;
            if (t.text == "!") n = Num::Float(Truth(n.c[0]) ? 0 : 1);
            return Value{n};
        }
        return Postfix();
    }
    Value Postfix() {
        Value v = Primary();
        while (true) {
            Token t = p_.Peek();
            if (!t.IsPunct(".")) return v;
            p_.Next();
            Token m = p_.ExpectIdentifier("a component name after '.'");
            Num n = AsNum(v, m);
            int idx = MemberIndex(m.text);
            if (m.text == "gray" || m.text == "grey") {
                v = Value{Num::Float(0.297 * n.At(0) + 0.589 * n.At(1) + 0.114 * n.At(2))};
                continue;
            }
            if (idx < 0) p_.Fail(m, "unknown component ." + m.text);
            v = Value{Num::Float(n.At(idx))};
        }
    }

    // ---- primaries ----
    Value Primary() {
        Token t = p_.Next();
        TokenStream::Nest guard(p_, t);
        switch (t.kind) {
            case TokKind::Number:
                return Value{Num::Float(t.number)};
            case TokKind::String:
                return Value{t.text};
            case TokKind::Punct:
                if (t.IsPunct("(")) {
                    Value v = Ternary();
                    p_.ExpectPunct(")", "closing '('");
                    return v;
                }
                if (t.IsPunct("<")) return VectorLiteral(t);
                p_.Fail(t, "expected an expression, got '" + t.text + "'");
            case TokKind::Identifier:
                return Word(t);
            default:
                p_.Fail(t, t.kind == TokKind::End
                               ? "expected an expression, got the end of the file"
                               : "expected an expression, got '" + t.text + "'");
        }
    }

    // < a, b [, c [, d [, e]]] >: components as POV-Ray reads floats, commas optional.
    Value VectorLiteral(const Token &open) {
        Num n;
        n.n = 0;
        while (true) {
            Token at = p_.Peek();
            if (at.IsPunct(">") && n.n >= 2) {
                p_.Next();
                break;
            }
            Value v = Add();
            if (n.n >= 5) p_.Fail(at, "a vector has at most 5 components");
            n.c[n.n++] = Float(v, at);
            p_.AcceptPunct(",");
            if (at.kind == TokKind::End) p_.Fail(open, "vector not closed by '>'");
        }
        return Value{n};
    }

    std::vector<Value> Args(const Token &fn, size_t minCount, size_t maxCount) {
        p_.ExpectPunct("(", "after " + fn.text);
        std::vector<Value> args;
        if (!p_.AcceptPunct(")")) {
            while (true) {
                args.push_back(p_.ReadDeclaredValue());
                if (p_.AcceptPunct(")")) break;
                p_.ExpectPunct(",", "between the arguments of " + fn.text);
            }
        }
        if (args.size() < minCount || args.size() > maxCount) {
            std::string want = minCount == maxCount
                                   ? std::to_string(minCount)
                                   : std::to_string(minCount) + " to " + std::to_string(maxCount);
            p_.Fail(fn, fn.text + " expects " + want + " argument(s), got " +
                            std::to_string(args.size()));
        }
        return args;
    }
    std::string Str(const Value &v, const Token &at) {
        if (v.Kind() != VKind::String)
            p_.Fail(at, std::string("expected a string, got ") + v.KindName());
        return std::get<std::string>(v.d);
    }

    static std::string FormatStr(double f, int len, int prec) {
        // POV-Ray's str(F, L, P): at least |L| characters (zero-padded when L < 0), P digits
        // after the point (6 when P < 0).
        char buf[512];
        int width = std::min(std::abs(len), 200);
        if (prec < 0) prec = 6;  // measured: str(1.23456, 0, -1) is "1.234560"
        {
            std::snprintf(buf, sizeof(buf), len < 0 ? "%0*.*f" : "%*.*f", width, std::min(prec, 60),
                          f);
        }
        return buf;
    }

    Value Word(const Token &t) {
        const std::string &w = t.text;
        auto num = [](double v) { return Value{Num::Float(v)}; };
        auto vec = [](double a, double b, double c) { return Value{Num::Vec(a, b, c)}; };
        // constants
        if (w == "x") return vec(1, 0, 0);
        if (w == "y") return vec(0, 1, 0);
        if (w == "z") return vec(0, 0, 1);
        if (w == "t") {
            Num n;
            n.n = 4;
            n.c[3] = 1;
            return Value{n};
        }
        if (w == "u" || w == "v") {
            Num n;
            n.n = 2;
            n.c[w == "u" ? 0 : 1] = 1;
            return Value{n};
        }
        if (w == "pi") return num(kPi);
        if (w == "tau") return num(2 * kPi);
        if (w == "true" || w == "yes" || w == "on") return num(1);
        if (w == "false" || w == "no" || w == "off") return num(0);
        if (w == "clock") return num(p_.opt_.clock);
        const PovImportOptions &o = p_.opt_;
        const bool animated = o.finalFrame > o.initialFrame;
        if (w == "clock_delta")
            return num(animated ? (o.finalClock - o.initialClock) / (o.finalFrame - o.initialFrame)
                                : 0);
        if (w == "clock_on") return num(animated ? 1 : 0);
        if (w == "initial_clock") return num(o.initialClock);
        if (w == "final_clock") return num(o.finalClock);
        if (w == "initial_frame") return num(o.initialFrame);
        if (w == "final_frame") return num(o.finalFrame);
        if (w == "frame_number") return num(o.frameNumber);
        if (w == "image_width") return num(p_.opt_.width);
        if (w == "image_height") return num(p_.opt_.height);
        if (w == "version") return num(3.7);
        // colours
        if (w == "rgb" || w == "rgbf" || w == "rgbt" || w == "rgbft" || w == "srgb" ||
            w == "srgbf" || w == "srgbt" || w == "srgbft" || w == "color" || w == "colour") {
            p_.Unget(t);
            return Value{p_.ParseColor()};
        }
        // user identifiers
        if (Value *v = p_.Lookup(w)) {
            if (v->Kind() == VKind::Array) return ArrayElement(t, *v);
            if (v->Kind() == VKind::Function) {
                // A function's name alone is the function (a macro's argument, a #declare).
                if (!p_.Peek().IsPunct("(")) return *v;
                return CallFunction(t, *v);
            }
            return *v;
        }
        return Builtin(t);
    }

    Value ArrayElement(const Token &t, const Value &arr) {
        if (!p_.AcceptPunct("[")) return arr;  // the array itself (an argument)
        const Array &a = *std::get<std::shared_ptr<Array>>(arr.d);
        size_t flat = 0;
        size_t k = 0;
        while (true) {
            Token at = p_.Peek();
            double i = Float(Ternary(), at);
            p_.ExpectPunct("]", "closing the array index");
            if (k >= a.dims.size())
                p_.Fail(at,
                        t.text + " has only " + std::to_string(a.dims.size()) + " dimension(s)");
            int ii = int(std::floor(i + 1e-9));
            if (ii < 0 || ii >= a.dims[k])
                p_.Fail(at, "array index " + FormatDouble(i) + " out of range [0, " +
                                std::to_string(a.dims[k] - 1) + "] for " + t.text);
            flat = flat * a.dims[k] + ii;
            ++k;
            if (!p_.AcceptPunct("[")) break;
        }
        if (k != a.dims.size()) {
            // A sub-array: POV-Ray has no such value.
            p_.Fail(t, t.text + " needs " + std::to_string(a.dims.size()) + " indices");
        }
        if (!a.items[flat]) p_.Fail(t, "array element " + t.text + " is not initialised");
        return *a.items[flat];
    }

    // A declared function called in a parse-time expression: inlined by the translator with the
    // argument values, then evaluated.
    Value CallFunction(const Token &t, const Value &fv) {
        std::vector<Value> args = Args(t, 0, 64);
        // A pigment function's colour, whose members the expression may then take (.red, .x):
        // functions.inc's eval_pigment.
        if (const auto &fd = std::get<std::shared_ptr<FunctionDef>>(fv.d);
            fd && fd->pigmentFunction && fd->pigment) {
            if (args.size() != 3)
                p_.Fail(t, "pigment function '" + t.text + "' takes 3 arguments, got " +
                               std::to_string(args.size()));
            PatternDesc holder;  // its noise as the scene has set it so far
            holder.pigment = fd->pigment;
            p_.ResolveSceneNoise(holder);
            const PigmentDesc &pig = *holder.pigment;
            const Point3 at(Float(args[0], t), Float(args[1], t), Float(args[2], t));
            const ColorFT c = PigmentColor(pig, pig.objectFromPattern.ApplyInversePoint(at));
            Num n;
            n.n = 5;
            n.color = true;
            n.c[0] = c.rgb.r, n.c[1] = c.rgb.g, n.c[2] = c.rgb.b, n.c[3] = c.filter;
            n.c[4] = c.transmit;
            return Value{n};
        }
        FunctionDef call;
        call.name = "(call)";
        call.params = {"x", "y", "z"};
        Token tok = t;
        call.body.push_back(tok);
        tok.kind = TokKind::Punct;
        tok.text = "(";
        call.body.push_back(tok);
        for (size_t i = 0; i < args.size(); ++i) {
            if (i) {
                tok.kind = TokKind::Punct;
                tok.text = ",";
                call.body.push_back(tok);
            }
            Token n = t;
            n.kind = TokKind::Number;
            n.number = Float(args[i], t);
            n.text = FormatDouble(n.number);
            call.body.push_back(n);
        }
        tok.kind = TokKind::Punct;
        tok.text = ")";
        call.body.push_back(tok);
        auto lookup = [this](std::string_view name) -> const FunctionDef * {
            Value *v = p_.Lookup(std::string(name));
            if (!v || v->Kind() != VKind::Function) return nullptr;
            return std::get<std::shared_ptr<FunctionDef>>(v->d).get();
        };
        // Pattern and pigment functions are evaluated as the renderer evaluates them, with the
        // scene's noise as set so far.
        auto desc = TranslateFunctionPattern(call, lookup, size_t(8) << 20, nullptr);
        if (auto *err = std::get_if<FunctionError>(&desc))
            p_.Fail(err->where.file >= 0 ? err->where : t, err->message);
        PatternDesc pat;
        pat.kind = PatternDesc::Kind::Function;
        pat.function = std::get<std::shared_ptr<FunctionPatternDesc>>(desc);
        p_.ResolveSceneNoise(pat);
        return Value{Num::Float(FunctionPatternValue(*pat.function, Point3{0, 0, 0}))};
    }

    Value Builtin(const Token &t) {
        const std::string &w = t.text;
        auto num = [](double v) { return Value{Num::Float(v)}; };
        using F1 = double (*)(double);
        static const std::pair<const char *, F1> kUnary[] = {
            {"abs", std::fabs},    {"acos", std::acos},   {"acosh", std::acosh},
            {"asin", std::asin},   {"asinh", std::asinh}, {"atan", std::atan},
            {"atanh", std::atanh}, {"ceil", std::ceil},   {"cos", std::cos},
            {"cosh", std::cosh},   {"exp", std::exp},     {"floor", std::floor},
            {"ln", std::log},      {"log", std::log10},   {"sin", std::sin},
            {"sinh", std::sinh},   {"sqrt", std::sqrt},   {"tan", std::tan},
            {"tanh", std::tanh}};
        for (auto &[name, f] : kUnary) {
            if (w == name) {
                auto a = Args(t, 1, 1);
                return num(f(Float(a[0], t)));
            }
        }
        // POV-Ray converts to an integer and back: int(-0.5) is 0, not -0 (+ 0.0 drops the sign).
        if (w == "int") return num(std::trunc(Float(Args(t, 1, 1)[0], t)) + 0.0);
        if (w == "radians") return num(Float(Args(t, 1, 1)[0], t) * kPi / 180);
        if (w == "degrees") return num(Float(Args(t, 1, 1)[0], t) * 180 / kPi);
        if (w == "atan2" || w == "pow" || w == "mod" || w == "div") {
            auto a = Args(t, 2, 2);
            double x = Float(a[0], t), y = Float(a[1], t);
            if (w == "atan2") return num(std::atan2(x, y));
            if (w == "pow") return num(std::pow(x, y));
            if (w == "mod") return num(std::fmod(x, y));
            return num(std::trunc(x / y) + 0.0);
        }
        if (w == "min" || w == "max") {
            auto a = Args(t, 1, 1000);
            double r = Float(a[0], t);
            for (auto &v : a) r = w == "min" ? std::min(r, Float(v, t)) : std::max(r, Float(v, t));
            return num(r);
        }
        if (w == "select") {
            auto a = Args(t, 3, 4);
            double c = Float(a[0], t);
            if (a.size() == 3) return c < 0 ? a[1] : a[2];
            return c < 0 ? a[1] : c == 0 ? a[2] : a[3];
        }
        if (w == "bitwise_and" || w == "bitwise_or" || w == "bitwise_xor") {
            auto a = Args(t, 2, 1000);
            long long r = (long long)Float(a[0], t);
            for (size_t i = 1; i < a.size(); ++i) {
                long long b = (long long)Float(a[i], t);
                r = w == "bitwise_and" ? (r & b) : w == "bitwise_or" ? (r | b) : (r ^ b);
            }
            return num(double(r));
        }
        if (w == "vlength") return num(Length(AsNum(Args(t, 1, 1)[0], t).V3()));
        if (w == "vnormalize") {
            Vec3 v = AsNum(Args(t, 1, 1)[0], t).V3();
            double l = Length(v);
            if (l == 0) p_.Fail(t, "vnormalize of a zero vector");
            return Value{Num::Vec(v.x / l, v.y / l, v.z / l)};
        }
        if (w == "vdot" || w == "vcross") {
            auto a = Args(t, 2, 2);
            Vec3 p = AsNum(a[0], t).V3(), q = AsNum(a[1], t).V3();
            if (w == "vdot") return num(Dot(p, q));
            Vec3 c = Cross(p, q);
            return Value{Num::Vec(c.x, c.y, c.z)};
        }
        if (w == "vrotate") {
            auto a = Args(t, 2, 2);
            Vec3 r = RotateXYZ(AsNum(a[0], t).V3(), AsNum(a[1], t).V3());
            return Value{Num::Vec(r.x, r.y, r.z)};
        }
        if (w == "vaxis_rotate") {
            auto a = Args(t, 3, 3);
            Vec3 p = AsNum(a[0], t).V3(), ax = AsNum(a[1], t).V3();
            double ang = Float(a[2], t) * kPi / 180;
            double l = Length(ax);
            if (l == 0) p_.Fail(t, "vaxis_rotate about a zero axis");
            ax = ax / l;
            // Rodrigues' formula with POV-Ray's (left-handed) sense of rotation.
            Vec3 r = p * std::cos(ang) + Cross(ax, p) * std::sin(ang) +
                     ax * (Dot(ax, p) * (1 - std::cos(ang)));
            return Value{Num::Vec(r.x, r.y, r.z)};
        }
        if (w == "defined") {
            p_.ExpectPunct("(", "after defined");
            Token name = p_.ExpectIdentifier("an identifier");
            p_.ExpectPunct(")", "closing defined(");
            return num(p_.Lookup(name.text) ? 1 : 0);
        }
        if (w == "dimensions" || w == "dimension_size") {
            p_.ExpectPunct("(", "after " + w);
            Token name = p_.ExpectIdentifier("an array");
            Value *v = p_.Lookup(name.text);
            if (!v || v->Kind() != VKind::Array) p_.Fail(name, name.text + " is not an array");
            const Array &a = *std::get<std::shared_ptr<Array>>(v->d);
            if (w == "dimensions") {
                p_.ExpectPunct(")", "closing dimensions(");
                return num(double(a.dims.size()));
            }
            p_.ExpectPunct(",", "in dimension_size");
            int k = int(p_.ParseFloat("a dimension"));
            p_.ExpectPunct(")", "closing dimension_size(");
            if (k < 1 || k > int(a.dims.size()))
                p_.Fail(name, "dimension " + std::to_string(k) + " out of range");
            return num(a.dims[k - 1]);
        }
        // strings
        if (w == "str") {
            auto a = Args(t, 3, 3);
            return Value{FormatStr(Float(a[0], t), int(Float(a[1], t)), int(Float(a[2], t)))};
        }
        if (w == "vstr") {
            auto a = Args(t, 5, 5);
            int n = std::clamp(int(Float(a[0], t)), 1, 5);
            Num v = AsNum(a[1], t);
            std::string sep = Str(a[2], t), s;
            for (int i = 0; i < n; ++i) {
                if (i) s += sep;
                s += FormatStr(v.At(i), int(Float(a[3], t)), int(Float(a[4], t)));
            }
            return Value{s};
        }
        if (w == "concat") {
            auto a = Args(t, 1, 1000);
            std::string s;
            for (auto &v : a) s += Str(v, t);
            return Value{s};
        }
        if (w == "chr") return Value{std::string(1, char(int(Float(Args(t, 1, 1)[0], t))))};
        if (w == "strlen") return num(double(Str(Args(t, 1, 1)[0], t).size()));
        if (w == "strupr" || w == "strlwr") {
            std::string s = Str(Args(t, 1, 1)[0], t);
            for (char &c : s)
                c = char(w == "strupr" ? std::toupper((unsigned char)c)
                                       : std::tolower((unsigned char)c));
            return Value{s};
        }
        if (w == "substr") {
            auto a = Args(t, 3, 3);
            std::string s = Str(a[0], t);
            int pos = int(Float(a[1], t)), len = int(Float(a[2], t));
            if (pos < 1 || len < 0 || size_t(pos - 1 + len) > s.size())
                p_.Fail(t, "substr: position " + std::to_string(pos) + " and length " +
                               std::to_string(len) + " are outside the string (length " +
                               std::to_string(s.size()) + ")");
            return Value{s.substr(pos - 1, len)};
        }
        if (w == "strcmp") {
            auto a = Args(t, 2, 2);
            return num(double(Str(a[0], t).compare(Str(a[1], t))));
        }
        if (w == "val") return num(std::atof(Str(Args(t, 1, 1)[0], t).c_str()));
        if (w == "asc") {
            std::string s = Str(Args(t, 1, 1)[0], t);
            return num(s.empty() ? 0 : (unsigned char)s[0]);
        }
        if (w == "file_exists") {
            std::string s = Str(Args(t, 1, 1)[0], t);
            std::error_code ec;
            std::filesystem::path base = std::filesystem::path(p_.scene_.path).parent_path();
            return num(std::filesystem::exists(base / s, ec) ? 1 : 0);
        }
        if (w == "seed") {
            // A new stream whose state is the seed; POV-Ray returns its number.
            p_.randStreams_.push_back(uint32_t(int(Float(Args(t, 1, 1)[0], t))));
            return num(double(p_.randStreams_.size() - 1));
        }
        if (w == "rand") {
            // POV-Ray 3.7's generator (support/randomsequences.cpp): a 32-bit linear
            // congruence, state * 1812433253 + 12345, scaled by 1 / (2^32 - 1).
            int i = int(Float(Args(t, 1, 1)[0], t));
            if (i < 0 || i >= int(p_.randStreams_.size()))
                p_.Fail(t, "rand(" + std::to_string(i) +
                               "): no such random stream (make one with seed())");
            uint32_t &state = p_.randStreams_[i];
            state = state * 1812433253u + 12345u;
            return num(double(state) / double(0xFFFFFFFFu));
        }
        if (w == "vturbulence" || w == "trace" || w == "inside" || w == "min_extent" ||
            w == "max_extent" || w == "eval_pigment")
            p_.Fail(t, w + "() is not supported by zeroset's SDL importer yet");
        p_.Fail(t, "unknown identifier '" + w + "'");
    }

    ExprReader &p_;
};

// ---- ExprReader entry points --------------------------------------------------------------------

// Everywhere outside parentheses POV-Ray reads the additive level (Parse_Rel_Factor):
// #declare values, macro arguments, array initialisers, object parameters.
Value ExprReader::ParseExpr() { return ExprParser(*this).Additive(); }

Num ExprReader::ParseNum(std::string_view what) {
    Token at = Peek();
    Value v = ExprParser(*this).Additive();
    if (v.Kind() != VKind::Num) Fail(at, "expected " + std::string(what) + ", got " + v.KindName());
    return std::get<Num>(v.d);
}

double ExprReader::ParseFloat(std::string_view what) { return ParseNum(what).c[0]; }

double ExprReader::ParseCondition(std::string_view what) {
    Token at = Peek();
    Value v = ExprParser(*this).Ternary();
    if (v.Kind() != VKind::Num) Fail(at, "expected " + std::string(what) + ", got " + v.KindName());
    return std::get<Num>(v.d).c[0];
}

double ExprReader::ParseListFloat(std::string_view what) { return ParseFloat(what); }

Vec3 ExprReader::ParseVector(std::string_view what) { return ParseNum(what).V3(); }

std::string ExprReader::ParseString(std::string_view what) {
    // A string primary only: no look-ahead for operators, so `#include "x.inc"` does not run
    // the directive that follows it before the include.
    Token at = Peek();
    Value v = ExprParser(*this).PrimaryOnly();
    if (v.Kind() != VKind::String)
        Fail(at, "expected " + std::string(what) + ", got " + v.KindName());
    return std::get<std::string>(v.d);
}

bool ExprReader::IsStringStart(const Token &t) {
    if (t.kind == TokKind::String) return true;
    if (t.kind != TokKind::Identifier) return false;
    static const char *kFns[] = {"concat", "str", "chr", "substr", "strupr", "strlwr", "vstr"};
    for (const char *f : kFns)
        if (t.text == f) return true;
    Value *v = Lookup(t.text);
    return v && v->Kind() == VKind::String;
}

bool ExprReader::FloatFollows() {
    // `flag`, `flag on`, `flag false`, `flag 0`: an expression follows only if it starts like one.
    Token t = Peek();
    if (t.kind == TokKind::Number || t.IsPunct("(") || t.IsPunct("!") || t.IsPunct("-") ||
        t.IsPunct("+") || t.IsWord("on") || t.IsWord("off") || t.IsWord("true") ||
        t.IsWord("false") || t.IsWord("yes") || t.IsWord("no"))
        return true;
    if (t.kind == TokKind::Identifier) {
        Value *v = Lookup(t.text);
        return v && v->Kind() == VKind::Num && std::get<Num>(v->d).n == 1;
    }
    return false;
}

bool ExprReader::ParseBool() {
    return FloatFollows() ? std::fabs(ParseFloat("a boolean")) > 1e-10 : true;
}

double ExprReader::ParseOptionalFloat(double absent, const char *what) {
    return FloatFollows() ? ParseFloat(what) : absent;
}

Num ExprReader::ParseColor() {
    Token t = Next();
    Num c;
    c.n = 5;
    c.color = true;
    auto fromExpr = [&](int comps, bool srgb, bool hasF, bool hasT) {
        const Token at = Peek();
        Num v = ParseNum("a colour");
        Num r;
        r.n = 5;
        r.color = true;
        if (v.n == 1) {
            for (int i = 0; i < comps; ++i) r.c[i] = v.c[0];
        } else {
            for (int i = 0; i < comps && i < 5; ++i) r.c[i] = v.At(i);
        }
        if (!hasF && hasT) {  // rgbt: the 4th number is transmit
            r.c[4] = r.c[3];
            r.c[3] = 0;
        } else if (!hasF && !hasT && !v.color) {
            r.c[3] = r.c[4] = 0;
        }
        if (v.color && comps == 3) {
            r.c[3] = v.c[3];
            r.c[4] = v.c[4];
        } else if (comps == 3 && !v.color && v.n > 3) {
            // rgb <r, g, b, f [, t]>: POV-Ray takes the extra numbers as filter and transmit.
            Warn(at, "a vector of " + std::to_string(v.n) +
                         " after rgb: its 4th and 5th numbers are filter and transmit (as "
                         "POV-Ray reads them)");
            r.c[3] = v.At(3);
            r.c[4] = v.n > 4 ? v.At(4) : 0;
        }
        if (srgb)
            for (int i = 0; i < 3; ++i) r.c[i] = SrgbToLinear(r.c[i]);
        return r;
    };
    if (t.IsWord("color") || t.IsWord("colour")) t = Next();
    if (t.IsWord("rgb"))
        c = fromExpr(3, false, false, false);
    else if (t.IsWord("rgbf"))
        c = fromExpr(4, false, true, false);
    else if (t.IsWord("rgbt"))
        c = fromExpr(4, false, false, true);
    else if (t.IsWord("rgbft"))
        c = fromExpr(5, false, true, true);
    else if (t.IsWord("srgb"))
        c = fromExpr(3, true, false, false);
    else if (t.IsWord("srgbf"))
        c = fromExpr(4, true, true, false);
    else if (t.IsWord("srgbt"))
        c = fromExpr(4, true, false, true);
    else if (t.IsWord("srgbft"))
        c = fromExpr(5, true, true, true);
    else if (t.IsWord("red") || t.IsWord("green") || t.IsWord("blue") || t.IsWord("filter") ||
             t.IsWord("transmit") || t.IsWord("gray") || t.IsWord("grey")) {
        Unget(t);  // the component keywords below
    } else {
        Unget(t);
        Num v = ParseNum("a colour");
        if (v.color) {
            c = v;
        } else {
            for (int i = 0; i < 5; ++i) c.c[i] = v.n == 1 ? (i < 3 ? v.c[0] : 0) : v.At(i);
        }
    }
    // Old-style component keywords may follow: color red 1 green 0.5 filter 0.2 ...
    while (true) {
        Token k = Peek();
        int idx = k.IsWord("red")        ? 0
                  : k.IsWord("green")    ? 1
                  : k.IsWord("blue")     ? 2
                  : k.IsWord("filter")   ? 3
                  : k.IsWord("transmit") ? 4
                                         : -1;
        if (k.IsWord("gray") || k.IsWord("grey")) {
            Next();
            double g = ParseFloat("a grey level");
            c.c[0] = c.c[1] = c.c[2] = g;
            continue;
        }
        // POV-Ray reads them after any colour, with or without the colour keyword.
        if (idx < 0) break;
        Next();
        c.c[idx] = ParseFloat("a colour component");
    }
    c.color = true;
    c.n = 5;
    return c;
}

std::shared_ptr<FunctionDef> ExprReader::ParseFunctionBody(std::vector<std::string> params,
                                                           Token at) {
    auto fn = std::make_shared<FunctionDef>();
    fn->params = params.empty() ? std::vector<std::string>{"x", "y", "z"} : std::move(params);
    ExpectPunct("{", "opening the function body");
    if (Peek().IsWord("pattern") || Peek().IsWord("pigment")) {
        const Token kw = Next();
        fn->pigmentFunction = kw.text == "pigment";
        ReadFunctionPigment(kw, *fn);
        ExpectPunct("}", ("closing the " + kw.text + " function").c_str());
        return fn;
    }
    int depth = 0;
    while (true) {
        Token t = Next();
        if (t.kind == TokKind::End) Fail(at, "the function body is not closed by '}'");
        if (t.IsPunct("{")) ++depth;
        if (t.IsPunct("}")) {
            if (depth == 0) break;
            --depth;
        }
        if (t.kind == TokKind::Identifier &&
            std::find(fn->params.begin(), fn->params.end(), t.text) == fn->params.end()) {
            // Declared floats and vector components are values when the function is declared.
            Value *v = Lookup(t.text);
            if (v && v->Kind() == VKind::Function)
                fn->captured[t.text] = std::get<std::shared_ptr<FunctionDef>>(v->d);
            if (v && v->Kind() == VKind::Array && Peek().IsPunct("[")) {
                Unget(t);
                Num n = ParseNum("an array element");
                t.kind = TokKind::Number;
                t.number = n.c[0];
                t.text = FormatDouble(n.c[0]);
            } else if (v && v->Kind() == VKind::Num) {
                Num n = std::get<Num>(v->d);
                double value = n.c[0];
                if (n.n > 1 || n.color) {
                    if (!Peek().IsPunct("."))
                        Fail(t, t.text +
                                    " is a vector; a function needs a float (use ."
                                    "x/.y/.z)");
                    Next();
                    Token m = ExpectIdentifier("a component name");
                    int idx = MemberIndex(m.text);
                    if (idx < 0) Fail(m, "unknown component ." + m.text);
                    value = n.At(idx);
                }
                t.kind = TokKind::Number;
                t.number = value;
                t.text = FormatDouble(value);
            } else if (t.text == "clock" || t.text == "image_width" || t.text == "image_height") {
                double value = t.text == "clock"         ? opt_.clock
                               : t.text == "image_width" ? opt_.width
                                                         : opt_.height;
                t.kind = TokKind::Number;
                t.number = value;
                t.text = FormatDouble(value);
            }
        }
        fn->body.push_back(std::move(t));
    }
    return fn;
}

}  // namespace zs::pov
