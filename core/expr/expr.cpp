#include "core/expr/expr.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

#include "core/format.h"

namespace zs {

namespace {

using Op = ExprNode::Op;

struct FunctionInfo {
    const char *name;
    Op op;
    int minArgs, maxArgs;  // maxArgs < 0: any number >= minArgs
};

const FunctionInfo kFunctions[] = {
    {"pow", Op::Pow, 2, 2},       {"sqrt", Op::Sqrt, 1, 1},   {"abs", Op::Abs, 1, 1},
    {"exp", Op::Exp, 1, 1},       {"log", Op::Log, 1, 1},     {"sin", Op::Sin, 1, 1},
    {"cos", Op::Cos, 1, 1},       {"min", Op::Min, 2, -1},    {"max", Op::Max, 2, -1},
    {"select", Op::Select, 3, 3}, {"ln", Op::Log, 1, 1},      {"log10", Op::Log10, 1, 1},
    {"tan", Op::Tan, 1, 1},       {"asin", Op::Asin, 1, 1},   {"acos", Op::Acos, 1, 1},
    {"atan", Op::Atan, 1, 1},     {"atan2", Op::Atan2, 2, 2}, {"sinh", Op::Sinh, 1, 1},
    {"cosh", Op::Cosh, 1, 1},     {"tanh", Op::Tanh, 1, 1},   {"asinh", Op::Asinh, 1, 1},
    {"acosh", Op::Acosh, 1, 1},   {"atanh", Op::Atanh, 1, 1}, {"floor", Op::Floor, 1, 1},
    {"ceil", Op::Ceil, 1, 1},     {"int", Op::Trunc, 1, 1},   {"mod", Op::Mod, 2, 2},
};

struct Failure {
    ExprError e;
};

class Parser {
  public:
    Parser(std::string_view text, const std::map<std::string, double> &constants,
           const std::vector<std::string> &functions)
        : s_(text), constants_(constants), functions_(functions) {}

    int ParseAll(std::vector<ExprNode> *nodes) {
        nodes_ = nodes;
        Skip();
        if (pos_ >= s_.size()) Fail(pos_, "the expression is empty");
        int root = Expr();
        Skip();
        if (pos_ < s_.size()) Fail(pos_, "expected an operator or the end, got " + TokenText());
        return root;
    }

  private:
    [[noreturn]] void Fail(size_t at, const std::string &m) { throw Failure{{at, m}}; }

    void Skip() {
        while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
    }
    bool Eat(char c) {
        Skip();
        if (pos_ < s_.size() && s_[pos_] == c) {
            ++pos_;
            return true;
        }
        return false;
    }
    std::string TokenText() {
        if (pos_ >= s_.size()) return "the end of the expression";
        char c = s_[pos_];
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            size_t e = pos_;
            while (e < s_.size() &&
                   (std::isalnum(static_cast<unsigned char>(s_[e])) || s_[e] == '_'))
                ++e;
            return "'" + std::string(s_.substr(pos_, e - pos_)) + "'";
        }
        return "'" + std::string(1, c) + "'";
    }
    int Add(ExprNode n) {
        if (nodes_->size() >= size_t(ExprProgram::kMaxNodes))
            Fail(n.offset, "expression too long (more than " +
                               std::to_string(ExprProgram::kMaxNodes) + " nodes)");
        // The passes over the tree (compilation, ToPov, ToPoly) recurse, so its height is
        // bounded; a long chain like x+x+...+x is as deep as it is long.
        int h = 0;
        for (int c : {n.a, n.b, n.c})
            if (c >= 0) h = std::max(h, heights_[size_t(c)]);
        if (++h > ExprProgram::kMaxTreeDepth)
            Fail(n.offset, "expression tree deeper than " +
                               std::to_string(ExprProgram::kMaxTreeDepth) +
                               " levels (a chain of N operators is N levels deep; group it "
                               "with parentheses)");
        nodes_->push_back(n);
        heights_.push_back(h);
        return int(nodes_->size()) - 1;
    }
    int Binary(Op op, int a, int b, size_t at) {
        // Arithmetic on constants folds to a constant, so that exponents such as 2^3, -2 or 1/2
        // are known when compiling: x^(2^3) is then x^8, defined for negative x as C's and
        // POV-Ray's pow is, in the point and the interval evaluators alike
        // (ExprFuzzRegression.ConstantExponentsFoldSoNegativeBasesAreDefined).
        if (std::optional<double> v = Folded(op, a, b)) {
            ExprNode c;
            c.op = Op::Const;
            c.value = *v;
            c.offset = at;
            return Add(c);
        }
        // Chains of negations and nots are shortened, exactly: -(-x) is x, and !!!x is !x (a
        // not is 0 or 1, and !!v is v for those). The tree, and so the POV-Ray text ToPov()
        // writes for it, then nests no deeper than two of them, so any chain reads back within
        // the SDL reader's nesting limit
        // (ExprFuzzRegression.ChainsOfNotsAndNegationsAreShortenedExactly).
        const std::vector<ExprNode> &t = *nodes_;
        if (op == Op::Neg && t[size_t(a)].op == Op::Neg) return t[size_t(a)].a;
        if (op == Op::Not && t[size_t(a)].op == Op::Not && t[size_t(t[size_t(a)].a)].op == Op::Not)
            return t[size_t(a)].a;
        ExprNode n;
        n.op = op;
        n.a = a;
        n.b = b;
        n.offset = at;
        return Add(n);
    }

    std::optional<double> Folded(Op op, int a, int b) const {
        auto constant = [&](int i) { return i >= 0 && (*nodes_)[size_t(i)].op == Op::Const; };
        // Every operation Binary() makes, so that a constant is a constant wherever it comes
        // from: the SDL reader folds constant POV-Ray text by evaluating it, so an expression and
        // its POV-Ray text read back must fold the same constants, or one takes a real power
        // (std::pow) where the other takes an integer one, and their values differ in the last
        // bits (ExprFuzzRegression.ConstantLogicFoldsLikeTheSdlReadersConstants: z^(3^!!1)). The
        // logic is the evaluator's own.
        const bool unary = op == Op::Neg || op == Op::Not;
        if (!constant(a) || (!unary && !constant(b))) return std::nullopt;
        const double u = (*nodes_)[size_t(a)].value, v = unary ? 0 : (*nodes_)[size_t(b)].value;
        double r;
        switch (op) {
            case Op::Neg:
                r = -u;
                break;
            case Op::Not:
                r = num::Not(u);
                break;
            case Op::Lt:
                r = num::Less(u, v);
                break;
            case Op::Le:
                r = num::LessEqual(u, v);
                break;
            case Op::Gt:
                r = num::Not(num::LessEqual(u, v));
                break;
            case Op::Ge:
                r = num::Not(num::Less(u, v));
                break;
            case Op::Eq:
                r = num::Equal(u, v);
                break;
            case Op::Ne:
                r = num::Not(num::Equal(u, v));
                break;
            case Op::And:
                r = num::And(u, v);
                break;
            case Op::Or:
                r = num::Or(u, v);
                break;
            case Op::Add:
                r = u + v;
                break;
            case Op::Sub:
                r = u - v;
                break;
            case Op::Mul:
                r = u * v;
                break;
            case Op::Div:
                r = u / v;
                break;
            case Op::Pow:
                r = std::pow(u, v);
                break;
            default:
                return std::nullopt;
        }
        if (!std::isfinite(r)) return std::nullopt;  // kept as written: 1/0 stays visible
        return r;
    }

    // True and consumed when the text at pos_ is exactly `op` (not the start of a longer one).
    bool EatOp(std::string_view op, std::string_view notFollowedBy = "") {
        Skip();
        if (s_.substr(pos_, op.size()) != op) return false;
        size_t e = pos_ + op.size();
        if (e < s_.size() && notFollowedBy.find(s_[e]) != std::string_view::npos) return false;
        pos_ = e;
        return true;
    }
    int Ternary(Op op, int a, int b, int c, size_t at) {
        ExprNode n;
        n.op = op;
        n.a = a;
        n.b = b;
        n.c = c;
        n.offset = at;
        return Add(n);
    }
    int Expr() {
        Skip();
        size_t at = pos_;
        if (++depth_ > 200) Fail(at, "expression nested too deeply");
        int c = Or();
        if (EatOp("?")) {
            int a = Expr();
            if (!EatOp(":")) Fail(pos_, "expected ':' of '?:', got " + TokenText());
            int b = Expr();
            c = Ternary(Op::Cond, c, a, b, at);
        }
        --depth_;
        return c;
    }
    int Or() {
        Skip();
        size_t at = pos_;
        int l = And();
        while (EatOp("||") || EatOp("|")) l = Binary(Op::Or, l, And(), at);
        return l;
    }
    int And() {
        Skip();
        size_t at = pos_;
        int l = Cmp();
        while (EatOp("&&") || EatOp("&")) l = Binary(Op::And, l, Cmp(), at);
        return l;
    }
    int Cmp() {
        Skip();
        size_t at = pos_;
        int l = Sum();
        for (;;) {
            if (EatOp("<="))
                l = Binary(Op::Le, l, Sum(), at);
            else if (EatOp(">="))
                l = Binary(Op::Ge, l, Sum(), at);
            else if (EatOp("!="))
                l = Binary(Op::Ne, l, Sum(), at);
            else if (EatOp("=="))
                l = Binary(Op::Eq, l, Sum(), at);
            else if (EatOp("<"))
                l = Binary(Op::Lt, l, Sum(), at);
            else if (EatOp(">"))
                l = Binary(Op::Gt, l, Sum(), at);
            else if (EatOp("="))
                l = Binary(Op::Eq, l, Sum(), at);
            else
                return l;
        }
    }
    int Sum() {
        Skip();
        size_t at = pos_;
        int l = Term();
        for (;;) {
            Skip();
            if (Eat('+'))
                l = Binary(Op::Add, l, Term(), at);
            else if (Eat('-'))
                l = Binary(Op::Sub, l, Term(), at);
            else
                return l;
        }
    }
    int Term() {
        Skip();
        size_t at = pos_;
        int l = Unary();
        for (;;) {
            Skip();
            if (Eat('*'))
                l = Binary(Op::Mul, l, Unary(), at);
            else if (Eat('/'))
                l = Binary(Op::Div, l, Unary(), at);
            else
                return l;
        }
    }
    int Unary() {
        Skip();
        size_t at = pos_;
        if (++depth_ > 200) Fail(at, "expression nested too deeply");
        int r;
        if (Eat('-'))
            r = Binary(Op::Neg, Unary(), -1, at);
        else if (EatOp("!", "="))
            r = Binary(Op::Not, Unary(), -1, at);
        else if (Eat('+'))
            r = Unary();
        else
            r = Power();
        --depth_;
        return r;
    }
    int Power() {
        Skip();
        size_t at = pos_;
        int base = Primary();
        Skip();
        if (Eat('^')) return Binary(Op::Pow, base, Unary(), at);
        return base;
    }
    int Primary() {
        Skip();
        size_t at = pos_;
        if (pos_ >= s_.size())
            Fail(at, "expected a number, a name or '(', got the end of the expression");
        char c = s_[pos_];
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
            std::string rest(s_.substr(pos_));
            char *end = nullptr;
            double v = std::strtod(rest.c_str(), &end);
            if (end == rest.c_str()) Fail(at, "bad number");
            if (std::isinf(v))
                Fail(at, "number '" + rest.substr(0, size_t(end - rest.c_str())) +
                             "' is out of the double range (at most about 1.8e308)");
            pos_ += size_t(end - rest.c_str());
            ExprNode n;
            n.value = v;
            n.offset = at;
            return Add(n);
        }
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            size_t e = pos_;
            while (e < s_.size() &&
                   (std::isalnum(static_cast<unsigned char>(s_[e])) || s_[e] == '_'))
                ++e;
            std::string name(s_.substr(pos_, e - pos_));
            // A caller's function may be a member, name.member.
            if (e < s_.size() && s_[e] == '.') {
                size_t m = e + 1;
                while (m < s_.size() &&
                       (std::isalnum(static_cast<unsigned char>(s_[m])) || s_[m] == '_'))
                    ++m;
                const std::string member(s_.substr(pos_, m - pos_));
                if (m > e + 1 &&
                    std::find(functions_.begin(), functions_.end(), member) != functions_.end()) {
                    name = member;
                    e = m;
                }
            }
            pos_ = e;
            Skip();
            if (pos_ < s_.size() && s_[pos_] == '(') {
                ++pos_;
                return Call(name, at);
            }
            ExprNode n;
            n.offset = at;
            if (name == "x")
                n.op = Op::X;
            else if (name == "y")
                n.op = Op::Y;
            else if (name == "z")
                n.op = Op::Z;
            else if (name == "pi")
                n.value = 3.14159265358979323846;
            else if (auto it = constants_.find(name); it != constants_.end())
                n.value = it->second;
            else {
                for (const FunctionInfo &f : kFunctions)
                    if (name == f.name) Fail(at, "function '" + name + "' needs arguments in ()");
                Fail(at, "unknown name '" + name + "' (expected x, y, z, pi or a constant)");
            }
            return Add(n);
        }
        if (Eat('(')) {
            int r = Expr();
            if (!Eat(')')) Fail(pos_, "expected ')', got " + TokenText());
            return r;
        }
        Fail(at, "expected a number, a name or '(', got " + TokenText());
    }
    int Call(const std::string &name, size_t at) {
        const FunctionInfo *fn = nullptr;
        for (const FunctionInfo &f : kFunctions)
            if (name == f.name) fn = &f;
        const auto caller = std::find(functions_.begin(), functions_.end(), name);
        if (caller != functions_.end()) {
            static constexpr FunctionInfo kCallerFunction{"", Op::Call, 3, 3};
            fn = &kCallerFunction;
        }
        if (!fn) {
            std::string known;
            for (const FunctionInfo &f : kFunctions)
                known += std::string(known.empty() ? "" : ", ") + f.name;
            Fail(at, "unknown function '" + name + "' (known: " + known + ")");
        }
        std::vector<int> args;
        Skip();
        if (!Eat(')')) {
            for (;;) {
                args.push_back(Expr());
                if (Eat(',')) continue;
                if (Eat(')')) break;
                Fail(pos_,
                     "expected ',' or ')' in the arguments of '" + name + "', got " + TokenText());
            }
        }
        int n = int(args.size());
        if (n < fn->minArgs || (fn->maxArgs >= 0 && n > fn->maxArgs)) {
            std::string want = fn->maxArgs < 0 ? "at least " + std::to_string(fn->minArgs)
                                               : std::to_string(fn->minArgs);
            Fail(at, "'" + name + "' takes " + want + " argument" + (fn->minArgs == 1 ? "" : "s") +
                         ", got " + std::to_string(n));
        }
        if (fn->op == Op::Min || fn->op == Op::Max) {
            int l = args[0];
            for (int i = 1; i < n; ++i) l = Binary(fn->op, l, args[size_t(i)], at);
            return l;
        }
        ExprNode node;
        node.op = fn->op;
        node.offset = at;
        if (fn->op == Op::Call) node.value = double(caller - functions_.begin());
        node.a = args[0];
        if (n > 1) node.b = args[1];
        if (n > 2) node.c = args[2];
        return Add(node);
    }

    std::string_view s_;
    const std::map<std::string, double> &constants_;
    const std::vector<std::string> &functions_;
    std::vector<ExprNode> *nodes_ = nullptr;
    std::vector<int> heights_;  // of each node's subtree
    size_t pos_ = 0;
    int depth_ = 0;
};

bool IsConst(const std::vector<ExprNode> &n, int i) { return n[size_t(i)].op == Op::Const; }

}  // namespace

std::string ExprNumber(double v) {
    // Constant folding can overflow (10^400): the text must still read back, here and in
    // POV-Ray, where "inf" and "nan" are unknown names (fuzz_expression).
    if (std::isnan(v)) return "((1e308*10) - (1e308*10))";
    if (std::isinf(v)) return v > 0 ? "(1e308*10)" : "(-1e308*10)";
    return FormatDouble(v);  // a folded -0 keeps its sign: 1/(-0) is -inf
}

std::variant<ExprProgram, ExprError> ParseExpression(std::string_view text,
                                                     const std::map<std::string, double> &constants,
                                                     const std::vector<std::string> &functions) {
    ExprProgram p;
    p.text_ = std::string(text);
    p.functions_ = functions;
    try {
        Parser parser(text, constants, functions);
        p.root_ = parser.ParseAll(&p.nodes_);
        p.Compile();
    } catch (const Failure &f) {
        return f.e;
    }
    return p;
}

void ExprProgram::Compile() {
    code_.clear();
    int depth = 0, maxDepth = 0;
    auto push = [&](Instr in, int delta) {
        code_.push_back(in);
        depth += delta;
        maxDepth = std::max(maxDepth, depth);
    };
    // Post-order emission; the stack effect of each op is its push minus its pops.
    auto emit = [&](auto &&self, int i) -> void {
        const ExprNode &n = nodes_[size_t(i)];
        switch (n.op) {
            case Op::Const:
                push({Op::Const, 0, n.value}, 1);
                return;
            case Op::X:
            case Op::Y:
            case Op::Z:
                push({n.op, 0, 0}, 1);
                return;
            case Op::Add:
            case Op::Sub:
            case Op::Mul:
            case Op::Div:
            case Op::Min:
            case Op::Max:
            case Op::Atan2:
            case Op::Mod:
            case Op::Lt:
            case Op::Le:
            case Op::Gt:
            case Op::Ge:
            case Op::Eq:
            case Op::Ne:
            case Op::And:
            case Op::Or:
                self(self, n.a);
                if (IsConst(nodes_, n.b)) {  // an immediate operand
                    push({n.op, 1, nodes_[size_t(n.b)].value}, 0);
                } else {
                    self(self, n.b);
                    push({n.op, 0, 0}, -1);
                }
                return;
            case Op::Pow:
                self(self, n.a);
                if (IsConst(nodes_, n.b)) {
                    double e = nodes_[size_t(n.b)].value;
                    bool integer = e == std::floor(e) && std::abs(e) <= 0x1p30;
                    push({Op::Pow, integer ? 2 : 1, e}, 0);
                } else {
                    self(self, n.b);
                    push({Op::Pow, 0, 0}, -1);
                }
                return;
            case Op::Select:
            case Op::Cond:
            case Op::Call:
                self(self, n.a);
                self(self, n.b);
                self(self, n.c);
                push({n.op, 0, n.value}, -2);
                return;
            default:
                self(self, n.a);
                push({n.op, 0, 0}, 0);
                return;
        }
    };
    emit(emit, root_);
    if (maxDepth > kMaxStack)
        throw Failure{{0, "expression needs " + std::to_string(maxDepth) +
                              " stack slots, above the limit " + std::to_string(kMaxStack)}};
}

bool ExprProgram::CallsFunctions() const {
    return std::any_of(nodes_.begin(), nodes_.end(),
                       [](const ExprNode &n) { return n.op == Op::Call; });
}

Vec3 ExprProgram::Gradient(const Point3 &p) const {
    using D = Dual<double>;
    D x{p.x, 0}, y{p.y, 0}, z{p.z, 0};
    Vec3 g;
    x.d = 1;
    g.x = Eval<D>(x, y, z).d;
    x.d = 0;
    y.d = 1;
    g.y = Eval<D>(x, y, z).d;
    y.d = 0;
    z.d = 1;
    g.z = Eval<D>(x, y, z).d;
    return g;
}

double ExprProgram::GradientBound(const Interval &x, const Interval &y, const Interval &z) const {
    using D = Dual<Interval>;
    D dx{x, 0.0}, dy{y, 0.0}, dz{z, 0.0};
    double s = 0;
    for (int k = 0; k < 3; ++k) {
        dx.d = k == 0 ? 1.0 : 0.0;
        dy.d = k == 1 ? 1.0 : 0.0;
        dz.d = k == 2 ? 1.0 : 0.0;
        D r = Eval<D>(dx, dy, dz);
        if (r.v.IsEmpty()) continue;  // undefined on the whole box: no surface there
        if (r.d.IsEmpty()) return kInf;
        double m = r.d.Mag();
        s += m * m;
    }
    return std::sqrt(s);
}

std::string ExprProgram::ToPov(const std::vector<std::string> *functionNames) const {
    // Parentheses only where precedence or the order of evaluation needs them, so that the text
    // nests no deeper than the expression and a long sum reads back within the SDL reader's
    // nesting limit (ExprFuzzRegression.PovTextNestsNoDeeperThanTheExpression). The text is
    // appended to one string by a recursion with small frames, so that a tree at the height limit
    // fits the stack under ASan too (a string temporary per level makes each level kilobytes deep
    // there).
    // The precedences are POV-Ray's and the native grammar's alike: | below &, & below the
    // comparisons, comparisons below + and -; each level is left-associative, so a chain of
    // comparisons is written flat: a parenthesis per comparison would nest a long chain deeper
    // than the SDL reader allows (ExprFuzzRegression.ChainsOfComparisonsAndLogicAreWrittenFlat).
    constexpr int kLowest = -2;
    auto precedence = [&](int i) {
        switch (nodes_[size_t(i)].op) {
            case Op::Or:
                return -2;
            case Op::And:
                return -1;
            case Op::Lt:
            case Op::Le:
            case Op::Gt:
            case Op::Ge:
            case Op::Eq:
            case Op::Ne:
                return 0;
            case Op::Add:
            case Op::Sub:
                return 1;
            case Op::Mul:
            case Op::Div:
                return 2;
            case Op::Neg:
                return 3;
            default:
                return 4;  // atoms, calls and the parenthesised forms below
        }
    };
    // Every other operation as a pattern: %a, %b, %c (or %A) are its operands. POV-Ray's function
    // language has no ?: and no ! (3.7 rejects both): c ? a : b is select((c = 0) - 0.5, a, b),
    // which takes a where c is nonzero or undefined (NaN is true, as in C; select(-abs(c), a, b)
    // would take b for a NaN c:
    // ExprFuzzRegression.ConditionThatIsUndefinedTakesTheTrueBranchInPovRayText), and !a is
    // (a = 0).
    auto pattern = [](Op op) -> const char * {
        switch (op) {
            case Op::Pow:
                return "pow(%a, %b)";
            case Op::Sqrt:
                return "sqrt(%a)";
            case Op::Abs:
                return "abs(%a)";
            case Op::Exp:
                return "exp(%a)";
            case Op::Log:
                return "ln(%a)";
            case Op::Sin:
                return "sin(%a)";
            case Op::Cos:
                return "cos(%a)";
            case Op::Min:
                return "min(%a, %b)";
            case Op::Max:
                return "max(%a, %b)";
            case Op::Select:
                return "select(%a, %b, %c)";
            case Op::Cond:
                return "select((%A = 0) - 0.5, %b, %c)";
            case Op::Not:
                return "(%A = 0)";
            case Op::Tan:
                return "tan(%a)";
            case Op::Asin:
                return "asin(%a)";
            case Op::Acos:
                return "acos(%a)";
            case Op::Atan:
                return "atan(%a)";
            case Op::Sinh:
                return "sinh(%a)";
            case Op::Cosh:
                return "cosh(%a)";
            case Op::Tanh:
                return "tanh(%a)";
            case Op::Asinh:
                return "asinh(%a)";
            case Op::Acosh:
                return "acosh(%a)";
            case Op::Atanh:
                return "atanh(%a)";
            case Op::Log10:
                return "log(%a)";
            case Op::Floor:
                return "floor(%a)";
            case Op::Ceil:
                return "ceil(%a)";
            case Op::Trunc:
                return "int(%a)";
            case Op::Atan2:
                return "atan2(%a, %b)";
            case Op::Mod:
                return "mod(%a, %b)";
            default:
                return "0";
        }
    };
    auto infix = [](Op op) -> const char * {
        switch (op) {
            case Op::Add:
                return " + ";
            case Op::Sub:
                return " - ";
            case Op::Mul:
                return "*";
            case Op::Div:
                return "/";
            case Op::Lt:
                return " < ";
            case Op::Le:
                return " <= ";
            case Op::Gt:
                return " > ";
            case Op::Ge:
                return " >= ";
            case Op::Eq:
                return " = ";
            case Op::Ne:
                return " != ";
            case Op::And:
                return " & ";
            default:
                return " | ";
        }
    };
    std::string out;
    auto emit = [&](auto &&self, int i, int minPrecedence) -> void {
        const ExprNode &n = nodes_[size_t(i)];
        const bool paren = precedence(i) < minPrecedence;
        if (paren) out += '(';
        switch (n.op) {
            case Op::Const:
                if (n.value < 0) out += '(';
                out += ExprNumber(n.value);
                if (n.value < 0) out += ')';
                break;
            case Op::X:
                out += 'x';
                break;
            case Op::Y:
                out += 'y';
                break;
            case Op::Z:
                out += 'z';
                break;
            case Op::Add:
            case Op::Sub:
            case Op::Mul:
            case Op::Div:
            case Op::Lt:
            case Op::Le:
            case Op::Gt:
            case Op::Ge:
            case Op::Eq:
            case Op::Ne:
            case Op::And:
            case Op::Or: {
                const int p = precedence(i);
                self(self, n.a, p);
                out += infix(n.op);
                self(self, n.b, p + 1);
                break;
            }
            case Op::Neg:
                out += '-';
                if (precedence(n.a) == 3) out += ' ';
                self(self, n.a, 3);
                break;
            case Op::Call: {  // name(a, b, c), a member after the arguments: P(a, b, c).red
                const std::string &name = functionNames && size_t(n.value) < functionNames->size()
                                              ? (*functionNames)[size_t(n.value)]
                                              : functions_[size_t(n.value)];
                const size_t dot = name.find('.');
                out += name.substr(0, dot);
                out += '(';
                self(self, n.a, kLowest);
                out += ", ";
                self(self, n.b, kLowest);
                out += ", ";
                self(self, n.c, kLowest);
                out += ')';
                if (dot != std::string::npos) out += name.substr(dot);
                break;
            }
            default:
                for (const char *c = pattern(n.op); *c; ++c) {
                    if (c[0] == '%' && (c[1] == 'a' || c[1] == 'A' || c[1] == 'b' || c[1] == 'c')) {
                        // %A is the left operand of a comparison, %a, %b, %c a call's arguments.
                        self(self,
                             c[1] == 'b'   ? n.b
                             : c[1] == 'c' ? n.c
                                           : n.a,
                             c[1] == 'A' ? 0 : kLowest);
                        ++c;
                    } else {
                        out += *c;
                    }
                }
        }
        if (paren) out += ')';
    };
    emit(emit, root_, kLowest);
    return out;
}

std::optional<Poly3> ExprProgram::ToPoly() const {
    auto conv = [&](auto &&self, int i) -> std::optional<Poly3> {
        const ExprNode &n = nodes_[size_t(i)];
        auto constant = [](double c) { return Poly3({Monomial{0, 0, 0, c}}); };
        switch (n.op) {
            case Op::Const:
                return constant(n.value);
            case Op::X:
                return Poly3({Monomial{1, 0, 0, 1}});
            case Op::Y:
                return Poly3({Monomial{0, 1, 0, 1}});
            case Op::Z:
                return Poly3({Monomial{0, 0, 1, 1}});
            case Op::Add:
            case Op::Sub:
            case Op::Mul: {
                auto a = self(self, n.a), b = self(self, n.b);
                if (!a || !b) return std::nullopt;
                if (n.op == Op::Add) return *a + *b;
                if (n.op == Op::Sub) return *a - *b;
                if (a->Degree() + b->Degree() > 16) return std::nullopt;
                return *a * *b;
            }
            case Op::Neg: {
                auto a = self(self, n.a);
                if (!a) return std::nullopt;
                return constant(0) - *a;
            }
            case Op::Div: {
                if (!IsConst(nodes_, n.b) || nodes_[size_t(n.b)].value == 0) return std::nullopt;
                auto a = self(self, n.a);
                if (!a) return std::nullopt;
                return *a * constant(1 / nodes_[size_t(n.b)].value);
            }
            case Op::Pow: {
                if (!IsConst(nodes_, n.b)) return std::nullopt;
                double e = nodes_[size_t(n.b)].value;
                if (e != std::floor(e) || e < 0 || e > 16) return std::nullopt;
                auto a = self(self, n.a);
                if (!a || a->Degree() * int(e) > 16) return std::nullopt;
                return a->Pow(int(e));
            }
            default:
                return std::nullopt;
        }
    };
    return conv(conv, root_);
}

}  // namespace zs
