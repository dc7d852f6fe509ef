// A small expression language for isosurfaces: F(x, y, z) written as text, like POV-Ray's
// function { } bodies. Grammar (precedence climbing, right-associative ^; the levels below + are
// POV-Ray's):
//   expr    := or ('?' expr ':' expr)?
//   or      := and (('|' | '||') and)*
//   and     := cmp (('&' | '&&') cmp)*
//   cmp     := sum (('<' | '<=' | '>' | '>=' | '=' | '==' | '!=') sum)*
//   sum     := term (('+' | '-') term)*
//   term    := unary (('*' | '/') unary)*
//   unary   := ('-' | '+' | '!') unary | power
//   power   := primary ('^' unary)?
//   primary := number | name | name '(' expr (',' expr)* ')' | '(' expr ')'
// Names: x, y, z, pi and caller-given constants; calls name(a, b, c) of caller-given functions of
// three arguments, which only the point evaluator computes (ExprCalls; a name may hold one '.',
// for a member: `P.red(x, y, z)`, written `P(x, y, z).red` in POV-Ray's syntax).
// Functions: pow(a,b), sqrt, abs, exp, log (natural; ln is the same), log10, sin, cos, tan, asin,
// acos, atan, atan2(y,x), sinh, cosh, tanh, asinh, acosh, atanh, floor, ceil, int (truncation),
// mod(a,b) = a − b·int(a/b) (C's fmod, sign of a), min(a,b,...), max(a,b,...), select(a,b,c) = a <
// 0 ? b : c (POV-Ray's). Comparisons and the logical operators give 1 or 0; a value is true when
// nonzero. The parsed program evaluates on doubles, intervals (an enclosure of F over a box) and
// duals (a directional derivative), all from one templated stack machine that allocates nothing.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "core/expr/dual.h"
#include "core/math/interval.h"
#include "core/poly/poly3.h"

namespace zs {

struct ExprNode {
    enum class Op {
        Const,
        X,
        Y,
        Z,
        Add,
        Sub,
        Mul,
        Div,
        Neg,
        Pow,
        Sqrt,
        Abs,
        Exp,
        Log,
        Sin,
        Cos,
        Min,
        Max,
        Select,
        Tan,
        Asin,
        Acos,
        Atan,
        Atan2,
        Sinh,
        Cosh,
        Tanh,
        Asinh,
        Acosh,
        Atanh,
        Log10,
        Floor,
        Ceil,
        Trunc,
        Mod,
        Lt,
        Le,
        Gt,
        Ge,
        Eq,
        Ne,
        And,
        Or,
        Not,
        Cond,  // a ? b : c
        Call   // a caller-given function (index `value`) at (a, b, c)
    };
    Op op = Op::Const;
    double value = 0;  // Const
    int a = -1, b = -1, c = -1;
    size_t offset = 0;  // where it starts in the text
};

// The caller-given functions a program calls, by their index in the names it was parsed with.
// Only the point evaluator calls them; over intervals a call is the whole real line, so that a
// program that calls one is never taken for a bounded function.
class ExprCalls {
  public:
    virtual ~ExprCalls() = default;
    virtual double Call(int function, double x, double y, double z) const = 0;
};

// A syntax or semantic error: `offset` is the 0-based byte offset in the text.
struct ExprError {
    size_t offset = 0;
    std::string message;
};

class ExprProgram {
  public:
    static constexpr int kMaxStack = 48;
    // Hard bounds of the parser (Limits::exprNodes, checked by Validate, is the adjustable one):
    // nodes, and the height of the tree, which the recursive passes over it need on the stack.
    static constexpr int kMaxNodes = 1'000'000;
    static constexpr int kMaxTreeDepth = 1000;

    const std::vector<ExprNode> &Nodes() const { return nodes_; }
    int Root() const { return root_; }
    const std::string &Text() const { return text_; }

    // F at a point, over a box (x, y, z intervals), or with a directional derivative.
    template <class T>
    T Eval(const T &x, const T &y, const T &z, const ExprCalls *calls = nullptr) const;

    double operator()(const Point3 &p) const { return Eval<double>(p.x, p.y, p.z); }
    Vec3 Gradient(const Point3 &p) const;
    // An enclosure of |∇F| over the box (may be +inf where the gradient is unbounded).
    double GradientBound(const Interval &x, const Interval &y, const Interval &z) const;

    // The expression written in POV-Ray's function syntax (pow for ^, no user constants); the
    // functions it calls by the names given (in call-index order), or by their own.
    std::string ToPov(const std::vector<std::string> *functionNames = nullptr) const;
    // The polynomial it is, if it is one (+, -, *, / by a constant, integer powers >= 0).
    std::optional<Poly3> ToPoly() const;
    // Some node calls a caller-given function.
    bool CallsFunctions() const;

  private:
    friend std::variant<ExprProgram, ExprError> ParseExpression(
        std::string_view, const std::map<std::string, double> &, const std::vector<std::string> &);
    struct Instr {
        ExprNode::Op op;
        // Pow: 2 for an integer constant exponent, 1 for a real one (in value), 0 for a variable
        // one. Other binary operations: 1 when the right operand is the constant in value, which
        // then takes no stack slot (so !a and its POV-Ray form (a = 0) need the same stack).
        int n = 0;
        double value = 0;
    };
    void Compile();
    std::vector<ExprNode> nodes_;
    int root_ = -1;
    std::vector<Instr> code_;
    std::string text_;
    std::vector<std::string> functions_;  // the names of the functions Call nodes index
};

// `functions` names the three-argument functions the text may call (ExprCalls, by index).
std::variant<ExprProgram, ExprError> ParseExpression(
    std::string_view text, const std::map<std::string, double> &constants = {},
    const std::vector<std::string> &functions = {});

// Exact decimal text of a double for generated expressions.
std::string ExprNumber(double v);

// ---- the evaluator ---------------------------------------------------------------------------

namespace expr_detail {
template <class T>
struct Ops {
    static T C(double v) { return T(v); }
};
template <>
struct Ops<Interval> {
    static Interval C(double v) { return Interval(v); }
    static Interval Unknown() { return Interval::Entire(); }
};
template <>
struct Ops<double> {
    static double C(double v) { return v; }
    static double Unknown() { return std::numeric_limits<double>::quiet_NaN(); }
};
template <class T>
struct Ops<Dual<T>> {
    static Dual<T> C(double v) { return {T(v), T(0.0)}; }
    static Dual<T> Unknown() { return {Ops<T>::Unknown(), Ops<T>::Unknown()}; }
};
}  // namespace expr_detail

template <class T>
T ExprProgram::Eval(const T &x, const T &y, const T &z, const ExprCalls *calls) const {
    using namespace num;
    T st[kMaxStack];
    T b;  // a binary operation's right operand: in.value when in.n is 1, else popped
    int sp = 0;
    for (const Instr &in : code_) {
        switch (in.op) {
            case ExprNode::Op::Const:
                st[sp++] = expr_detail::Ops<T>::C(in.value);
                break;
            case ExprNode::Op::X:
                st[sp++] = x;
                break;
            case ExprNode::Op::Y:
                st[sp++] = y;
                break;
            case ExprNode::Op::Z:
                st[sp++] = z;
                break;
            case ExprNode::Op::Add:
                b = in.n == 1 ? expr_detail::Ops<T>::C(in.value) : st[--sp];
                st[sp - 1] = st[sp - 1] + b;
                break;
            case ExprNode::Op::Sub:
                b = in.n == 1 ? expr_detail::Ops<T>::C(in.value) : st[--sp];
                st[sp - 1] = st[sp - 1] - b;
                break;
            case ExprNode::Op::Mul:
                b = in.n == 1 ? expr_detail::Ops<T>::C(in.value) : st[--sp];
                st[sp - 1] = st[sp - 1] * b;
                break;
            case ExprNode::Op::Div:
                b = in.n == 1 ? expr_detail::Ops<T>::C(in.value) : st[--sp];
                st[sp - 1] = st[sp - 1] / b;
                break;
            case ExprNode::Op::Neg:
                st[sp - 1] = -st[sp - 1];
                break;
            case ExprNode::Op::Pow:
                if (in.n == 0) {  // a variable exponent: C's pow (a negative base at integers)
                    --sp;
                    st[sp - 1] = PowVar(st[sp - 1], st[sp]);
                } else if (in.n == 1) {
                    st[sp - 1] = PowReal(st[sp - 1], in.value);
                } else {
                    st[sp - 1] = PowInt(st[sp - 1], int(in.value));
                }
                break;
            case ExprNode::Op::Sqrt:
                st[sp - 1] = Sqrt(st[sp - 1]);
                break;
            case ExprNode::Op::Abs:
                st[sp - 1] = Abs(st[sp - 1]);
                break;
            case ExprNode::Op::Exp:
                st[sp - 1] = Exp(st[sp - 1]);
                break;
            case ExprNode::Op::Log:
                st[sp - 1] = Log(st[sp - 1]);
                break;
            case ExprNode::Op::Sin:
                st[sp - 1] = Sin(st[sp - 1]);
                break;
            case ExprNode::Op::Cos:
                st[sp - 1] = Cos(st[sp - 1]);
                break;
            case ExprNode::Op::Min:
                b = in.n == 1 ? expr_detail::Ops<T>::C(in.value) : st[--sp];
                st[sp - 1] = Min(st[sp - 1], b);
                break;
            case ExprNode::Op::Max:
                b = in.n == 1 ? expr_detail::Ops<T>::C(in.value) : st[--sp];
                st[sp - 1] = Max(st[sp - 1], b);
                break;
            case ExprNode::Op::Select:
                sp -= 2;
                st[sp - 1] = Select(st[sp - 1], st[sp], st[sp + 1]);
                break;
            case ExprNode::Op::Cond:
                sp -= 2;
                st[sp - 1] = Cond(st[sp - 1], st[sp], st[sp + 1]);
                break;
            case ExprNode::Op::Call:
                sp -= 2;
                if constexpr (std::is_same_v<T, double>) {
                    st[sp - 1] = calls ? calls->Call(int(in.value), st[sp - 1], st[sp], st[sp + 1])
                                       : expr_detail::Ops<T>::Unknown();
                } else {
                    st[sp - 1] = expr_detail::Ops<T>::Unknown();
                }
                break;
            case ExprNode::Op::Tan:
                st[sp - 1] = Tan(st[sp - 1]);
                break;
            case ExprNode::Op::Asin:
                st[sp - 1] = Asin(st[sp - 1]);
                break;
            case ExprNode::Op::Acos:
                st[sp - 1] = Acos(st[sp - 1]);
                break;
            case ExprNode::Op::Atan:
                st[sp - 1] = Atan(st[sp - 1]);
                break;
            case ExprNode::Op::Sinh:
                st[sp - 1] = Sinh(st[sp - 1]);
                break;
            case ExprNode::Op::Cosh:
                st[sp - 1] = Cosh(st[sp - 1]);
                break;
            case ExprNode::Op::Tanh:
                st[sp - 1] = Tanh(st[sp - 1]);
                break;
            case ExprNode::Op::Asinh:
                st[sp - 1] = Asinh(st[sp - 1]);
                break;
            case ExprNode::Op::Acosh:
                st[sp - 1] = Acosh(st[sp - 1]);
                break;
            case ExprNode::Op::Atanh:
                st[sp - 1] = Atanh(st[sp - 1]);
                break;
            case ExprNode::Op::Log10:
                st[sp - 1] = Log10(st[sp - 1]);
                break;
            case ExprNode::Op::Floor:
                st[sp - 1] = Floor(st[sp - 1]);
                break;
            case ExprNode::Op::Ceil:
                st[sp - 1] = Ceil(st[sp - 1]);
                break;
            case ExprNode::Op::Trunc:  // int(): POV-Ray's 32-bit truncation
                st[sp - 1] = PovInt(st[sp - 1]);
                break;
            case ExprNode::Op::Not:
                st[sp - 1] = Not(st[sp - 1]);
                break;
            case ExprNode::Op::Atan2:
                b = in.n == 1 ? expr_detail::Ops<T>::C(in.value) : st[--sp];
                st[sp - 1] = Atan2(st[sp - 1], b);
                break;
            case ExprNode::Op::Mod:
                b = in.n == 1 ? expr_detail::Ops<T>::C(in.value) : st[--sp];
                st[sp - 1] = Mod(st[sp - 1], b);
                break;
            case ExprNode::Op::Lt:
                b = in.n == 1 ? expr_detail::Ops<T>::C(in.value) : st[--sp];
                st[sp - 1] = Less(st[sp - 1], b);
                break;
            case ExprNode::Op::Le:
                b = in.n == 1 ? expr_detail::Ops<T>::C(in.value) : st[--sp];
                st[sp - 1] = LessEqual(st[sp - 1], b);
                break;
            // POV-Ray's a > b is !(a <= b) and a >= b is !(a < b): true when an operand is NaN
            // (measured: docs/expressions.md).
            case ExprNode::Op::Gt:
                b = in.n == 1 ? expr_detail::Ops<T>::C(in.value) : st[--sp];
                st[sp - 1] = Not(LessEqual(st[sp - 1], b));
                break;
            case ExprNode::Op::Ge:
                b = in.n == 1 ? expr_detail::Ops<T>::C(in.value) : st[--sp];
                st[sp - 1] = Not(Less(st[sp - 1], b));
                break;
            case ExprNode::Op::Eq:
                b = in.n == 1 ? expr_detail::Ops<T>::C(in.value) : st[--sp];
                st[sp - 1] = Equal(st[sp - 1], b);
                break;
            case ExprNode::Op::Ne:
                b = in.n == 1 ? expr_detail::Ops<T>::C(in.value) : st[--sp];
                st[sp - 1] = Not(Equal(st[sp - 1], b));
                break;
            case ExprNode::Op::And:
                b = in.n == 1 ? expr_detail::Ops<T>::C(in.value) : st[--sp];
                st[sp - 1] = And(st[sp - 1], b);
                break;
            case ExprNode::Op::Or:
                b = in.n == 1 ? expr_detail::Ops<T>::C(in.value) : st[--sp];
                st[sp - 1] = Or(st[sp - 1], b);
                break;
        }
    }
    return st[0];
}

}  // namespace zs
