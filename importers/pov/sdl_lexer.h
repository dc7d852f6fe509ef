// POV-Ray 3.7 SDL tokens. A file is tokenized whole, once; the directive interpreter
// (sdl_parser.cpp) then walks token vectors, re-reading macro bodies and #while loops by index,
// as POV-Ray re-reads its input. Every token knows where it was written.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/scene.h"

namespace zs::pov {

enum class TokKind {
    Identifier,  // keywords too: the parser decides what a word means
    Number,
    String,     // text holds the decoded value
    Punct,      // { } ( ) [ ] < > , ; . : ? + - * / = ! & | <= >= !=
    Directive,  // #name; text holds the name without '#'
    End         // end of the token vector
};

struct Token {
    TokKind kind = TokKind::End;
    std::string text;
    double number = 0;
    int file = -1;  // index into the parser's file table
    int line = 0, column = 0;
    size_t begin = 0, end = 0;  // the bytes [begin, end) of the file's text it was read from

    bool Is(TokKind k, std::string_view t) const { return kind == k && text == t; }
    bool IsPunct(std::string_view t) const { return Is(TokKind::Punct, t); }
    bool IsWord(std::string_view t) const { return Is(TokKind::Identifier, t); }
};

// A lexical error: the message and where (1-based line and column in the file's text).
struct LexError {
    int line = 0, column = 0;
    std::string message;
};

// Tokenizes `text` (the file numbered `file`). Comments (// and nested /* */) and whitespace are
// dropped. Returns false and fills `error` on a bad character, an unterminated string or comment,
// or a malformed number. The vector ends with one End token.
bool Tokenize(std::string_view text, int file, std::vector<Token> &out, LexError &error);

// The words a #declare may not take: keywords an expression or a block reads as themselves.
bool IsReservedWord(std::string_view w);

}  // namespace zs::pov
