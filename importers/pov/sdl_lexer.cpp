#include "importers/pov/sdl_lexer.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace zs::pov {
namespace {

bool IsIdentStart(char c) { return std::isalpha((unsigned char)c) || c == '_'; }
bool IsIdentChar(char c) { return std::isalnum((unsigned char)c) || c == '_'; }

class Lexer {
  public:
    Lexer(std::string_view text, int file, std::vector<Token> &out, LexError &error)
        : s_(text), file_(file), out_(out), error_(error) {}

    bool Run() {
        while (SkipSpaceAndComments()) {
            if (failed_) return false;
            char c = s_[i_];
            int line = line_, col = Column();
            tokenStart_ = i_;
            if (IsIdentStart(c)) {
                size_t b = i_;
                while (i_ < s_.size() && IsIdentChar(s_[i_])) ++i_;
                Push(TokKind::Identifier, std::string(s_.substr(b, i_ - b)), 0, line, col);
            } else if (std::isdigit((unsigned char)c) ||
                       (c == '.' && i_ + 1 < s_.size() &&
                        std::isdigit((unsigned char)s_[i_ + 1]))) {
                if (!Number(line, col)) return false;
            } else if (c == '"') {
                if (!String(line, col)) return false;
            } else if (c == '#') {
                // POV-Ray allows blanks between '#' and the directive's name.
                ++i_;
                while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
                size_t b = i_;
                while (i_ < s_.size() && IsIdentChar(s_[i_])) ++i_;
                if (b == i_) return Fail(line, col, "expected a directive name after '#'");
                Push(TokKind::Directive, std::string(s_.substr(b, i_ - b)), 0, line, col);
            } else {
                static const char *kTwo[] = {"<=", ">=", "!="};
                std::string p(1, c);
                for (const char *two : kTwo)
                    if (i_ + 1 < s_.size() && s_[i_] == two[0] && s_[i_ + 1] == two[1]) p = two;
                if (p.size() == 1 &&
                    std::string_view("{}()[]<>,;.:?+-*/=!&|").find(c) == std::string_view::npos) {
                    std::string shown = std::isprint((unsigned char)c)
                                            ? "'" + p + "'"
                                            : "byte 0x" + Hex((unsigned char)c);
                    return Fail(line, col, "unexpected character " + shown);
                }
                i_ += p.size();
                Push(TokKind::Punct, p, 0, line, col);
            }
        }
        if (failed_) return false;
        tokenStart_ = i_;
        Push(TokKind::End, "", 0, line_, Column());
        return true;
    }

  private:
    static std::string Hex(unsigned v) {
        const char *d = "0123456789abcdef";
        return {d[v >> 4], d[v & 15]};
    }
    int Column() const { return int(i_ - lineStart_) + 1; }
    void Advance() {
        if (s_[i_] == '\n') {
            ++line_;
            lineStart_ = i_ + 1;
        }
        ++i_;
    }
    bool Fail(int line, int col, std::string msg) {
        failed_ = true;
        error_ = {line, col, std::move(msg)};
        return false;
    }
    void Push(TokKind k, std::string text, double v, int line, int col) {
        Token t;
        t.kind = k;
        t.text = std::move(text);
        t.number = v;
        t.file = file_;
        t.line = line;
        t.column = col;
        t.begin = tokenStart_;
        t.end = i_;
        out_.push_back(std::move(t));
    }

    // Returns true when a token follows; false at the end (or on an error, with failed_ set).
    bool SkipSpaceAndComments() {
        while (i_ < s_.size()) {
            char c = s_[i_];
            if (c == '\n' || c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
                Advance();
            } else if (c == '/' && i_ + 1 < s_.size() && s_[i_ + 1] == '/') {
                while (i_ < s_.size() && s_[i_] != '\n') ++i_;
            } else if (c == '/' && i_ + 1 < s_.size() && s_[i_ + 1] == '*') {
                // Block comments nest in POV-Ray.
                int line = line_, col = Column(), depth = 0;
                while (i_ < s_.size()) {
                    if (s_[i_] == '/' && i_ + 1 < s_.size() && s_[i_ + 1] == '*') {
                        ++depth;
                        i_ += 2;
                    } else if (s_[i_] == '*' && i_ + 1 < s_.size() && s_[i_ + 1] == '/') {
                        i_ += 2;
                        if (--depth == 0) break;
                    } else {
                        Advance();
                    }
                }
                if (depth > 0) return Fail(line, col, "unterminated /* comment");
            } else {
                return true;
            }
        }
        return false;
    }

    bool Number(int line, int col) {
        size_t b = i_;
        while (i_ < s_.size() && std::isdigit((unsigned char)s_[i_])) ++i_;
        if (i_ < s_.size() && s_[i_] == '.') {
            ++i_;
            while (i_ < s_.size() && std::isdigit((unsigned char)s_[i_])) ++i_;
        }
        if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
            size_t e = i_ + 1;
            if (e < s_.size() && (s_[e] == '+' || s_[e] == '-')) ++e;
            if (e < s_.size() && std::isdigit((unsigned char)s_[e])) {
                i_ = e;
                while (i_ < s_.size() && std::isdigit((unsigned char)s_[i_])) ++i_;
            }
        }
        std::string text(s_.substr(b, i_ - b));
        errno = 0;
        char *end = nullptr;
        double v = std::strtod(text.c_str(), &end);
        if (end != text.c_str() + text.size())
            return Fail(line, col, "malformed number '" + text + "'");
        // ERANGE is also underflow: a subnormal such as 1.2e-313 is a number (zeroset export
        // writes them); only overflow is out of range.
        if (errno == ERANGE && std::isinf(v))
            return Fail(line, col, "number '" + text + "' is out of the double range");
        Push(TokKind::Number, text, v, line, col);
        return true;
    }

    bool String(int line, int col) {
        ++i_;  // opening quote
        std::string v;
        while (true) {
            if (i_ >= s_.size() || s_[i_] == '\n')
                return Fail(line, col, "unterminated string (a string must close on its line)");
            char c = s_[i_];
            if (c == '"') {
                ++i_;
                break;
            }
            if (c == '\\' && i_ + 1 < s_.size()) {
                char e = s_[i_ + 1];
                i_ += 2;
                switch (e) {
                    case 'n':
                        v += '\n';
                        break;
                    case 't':
                        v += '\t';
                        break;
                    case 'r':
                        v += '\r';
                        break;
                    case 'a':
                        v += '\a';
                        break;
                    case 'b':
                        v += '\b';
                        break;
                    case 'f':
                        v += '\f';
                        break;
                    case 'v':
                        v += '\v';
                        break;
                    case '0':
                        v += '\0';
                        break;
                    case '\\':
                        v += '\\';
                        break;
                    case '\'':
                        v += '\'';
                        break;
                    case '"':
                        v += '"';
                        break;
                    default:
                        v += '\\';
                        v += e;
                        break;  // POV-Ray keeps unknown escapes
                }
                continue;
            }
            v += c;
            ++i_;
        }
        Push(TokKind::String, std::move(v), 0, line, col);
        return true;
    }

    std::string_view s_;
    int file_;
    std::vector<Token> &out_;
    LexError &error_;
    size_t i_ = 0, lineStart_ = 0, tokenStart_ = 0;
    int line_ = 1;
    bool failed_ = false;
};

}  // namespace

bool Tokenize(std::string_view text, int file, std::vector<Token> &out, LexError &error) {
    return Lexer(text, file, out, error).Run();
}

bool IsReservedWord(std::string_view w) {
    static const char *kWords[] = {"x",           "y",
                                   "z",           "t",
                                   "u",           "v",
                                   "pi",          "clock",
                                   "image_width", "image_height",
                                   "true",        "false",
                                   "yes",         "no",
                                   "on",          "off",
                                   "rgb",         "rgbf",
                                   "rgbt",        "rgbft",
                                   "color",       "colour",
                                   "sphere",      "box",
                                   "plane",       "union",
                                   "object",      "texture",
                                   "pigment",     "finish",
                                   "camera",      "light_source",
                                   "function",    "array"};
    for (const char *k : kWords)
        if (w == k) return true;
    return false;
}

}  // namespace zs::pov
