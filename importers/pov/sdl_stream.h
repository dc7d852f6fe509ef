// The SDL reader's first floor: the token stream. It reads files and macro bodies, runs the
// directives (#include, #if, #while, #for, #switch, #macro, #declare, ...) as the tokens go by,
// and keeps the symbol table. What a directive reads beyond tokens (a condition, a string, a
// declared value, #default's block) it asks of the floors above through the hooks at the end of
// the class, so nothing here depends on expressions or objects.
//
// The floors, each a class deriving from the one below and calling only down:
//   TokenStream (sdl_stream) -> ExprReader (sdl_expr: expressions) -> TextureReader (sdl_texture:
//   textures, transforms) -> ObjectReader (sdl_object: one reader per object kind, lights, the
//   camera) -> Parser (sdl_parser: declared values, the top level, the scene).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "importers/pov/pov_importer.h"
#include "importers/pov/sdl_lexer.h"
#include "importers/pov/sdl_value.h"

namespace zs::pov {

// Reads the file at `path` into `out`; false if it is not a readable regular file.
bool ReadWholeFile(const std::string &path, std::string &out);

class TokenStream {
  public:
    TokenStream(const PovImportOptions &opt, PovImportResult &result);
    virtual ~TokenStream() = default;
    TokenStream(const TokenStream &) = delete;
    TokenStream &operator=(const TokenStream &) = delete;

    Token Next();  // the next token after directives and macro calls
    Token Peek();
    // The next token as written, without running a directive or a macro (nullptr at the end
    // of a file or macro body): look-ahead that must not execute what follows.
    const Token *RawPeek() const;
    void Unget(Token t);
    bool AcceptPunct(std::string_view p);
    bool AcceptWord(std::string_view w);
    void ExpectPunct(std::string_view p, std::string_view what);
    Token ExpectIdentifier(std::string_view what);
    [[noreturn]] void Fail(const Token &at, const std::string &message) const;
    // Guards recursion (nested parentheses, objects, blocks): a depth limit, not a stack overflow.
    struct Nest {
        TokenStream &p;
        Nest(TokenStream &stream, const Token &at) : p(stream) {
            if (++p.nesting_ > p.opt_.maxNesting)
                p.Fail(at, "nested deeper than " + std::to_string(p.opt_.maxNesting) +
                               " levels (parentheses, vectors, objects, blocks or directives; " +
                               LimitNote("sdl_nesting", p.opt_.maxNesting) + ")");
        }
        ~Nest() { --p.nesting_; }
    };
    // Reads a balanced { ... } block after its keyword `kw` without looking inside.
    void SkipBlock(const Token &kw);
    void SkipBlockBody(const Token &kw);  // the same, its '{' already read
    void Warn(const Token &at, const std::string &message);
    FileLoc Loc(const Token &t) const;

    // ---- symbols ----
    Value *Lookup(const std::string &name);
    void Declare(const std::string &name, Value v, bool local, const Token &at);

    // ---- the original's appearance (PovSource) ----
    // Records that the source from `start` (a block's keyword) to the last token taken is to be
    // replaced as `kind`. A block must end at its '}', in the file it starts in; anything else
    // makes the source unwritable (PovSource::problem), never a wrong edit.
    void RecordEdit(const Token &start, PovSourceEdit::Kind kind, bool block = true);

    const PovImportOptions &opt_;
    PovImportResult &result_;
    SceneDesc &scene_;
    // The last #version's number; POV-Ray 3.7 reads a scene without one as 3.62.
    double languageVersion_ = 3.62;

  protected:
    // The file `name` (an #include, or an image a texture reads) in POV-Ray's search path: the
    // scene's folder, the including file's, -L folders, POV-Ray's library paths; `what` names
    // it in errors ("include file", "image file").
    std::string ResolveFile(const Token &at, const std::string &name, const std::string &what);
    // Opens the scene's text as the first file; Next() then reads it.
    void OpenText(std::string_view text, const std::string &name);
    // Writes the original's source with the recorded edits into the result (PovSource).
    void BuildSource();

    // ---- what directives read from the floors above ----
    virtual double ReadCondition(std::string_view what) = 0;  // a whole expression
    virtual double ReadFloat(std::string_view what) = 0;
    virtual std::string ReadString(std::string_view what) = 0;
    virtual Value ReadDeclaredValue() = 0;         // what #declare and macro arguments accept
    virtual void ReadDefault(const Token &t) = 0;  // #default { ... }, after the keyword

  private:
    struct Cond {
        enum class Kind { If, Else, While, For, Switch, Case };
        explicit Cond(Kind k) : kind(k) {}
        Kind kind;
        size_t condPos = 0;  // While: where the condition starts; For: the body start
        std::string forVar;
        double forEnd = 0, forStep = 1;
        long long iterations = 0;
        double switchValue = 0;
        bool matched = false;
        Token where;
    };
    struct Frame {
        int file = -1;
        size_t pos = 0, end = 0;
        bool isMacro = false, isInclude = false, ownsScope = false;
        Token caller;  // the #include or the macro call that opened it
        std::string macroName;
        std::vector<Cond> conds;
        // A macro's parameters given a bare identifier: POV-Ray passes those by reference, so
        // assigning the parameter assigns the caller's identifier (parameter -> scope, name).
        size_t scope = 0;
        std::map<std::string, std::pair<size_t, std::string>> byRef;
    };
    struct File {
        std::string path;
        std::string includeName;  // as the first #include of it named it
        std::string text;
        std::vector<Token> tokens;
        std::vector<PovSourceEdit> edits;
    };
    // The tokens Next() returned, newest last (Unget takes the newest back): the end of a block
    // just read, for RecordEdit.
    struct Taken {
        int file = -1;
        size_t end = 0;
        bool closeBrace = false;
    };

    const Token &RawNext();  // without directives or macros
    Token NextToken();       // Next() without the record of what was taken
    bool HandleDirective(const Token &t);
    // One function per directive family; `d` is the directive's name as written.
    double DirectiveCondition(const std::string &d);  // "( condition )" after #d
    void DirectiveIf(const Token &t, const std::string &d);
    void DirectiveIfdef(const Token &t, const std::string &d);
    void DirectiveElse(const Token &t, const std::string &d);
    void DirectiveWhile(const Token &t, const std::string &d);
    void DirectiveFor(const Token &t);
    void DirectiveSwitch(const Token &t, const std::string &d);
    void DirectiveCase(const Token &t, const std::string &d);
    void DirectiveBreak(const Token &t);
    void DirectiveMacro(const Token &t);
    void SkipToBranchEnd(const Token &from, bool stopAtElse, std::string *found);
    void IncludeFile(const Token &at, const std::string &name);
    void CallMacro(const Token &nameTok, const MacroDef &m);
    void EndDirective(const Token &t);
    void PopFrame();
    void WriteThrough(size_t scope, std::string name, const Value &v);
    void ParseDeclare(const Token &t, bool local);
    std::string Chain() const;
    int AddFile(const std::string &path, std::string_view text);

    int nesting_ = 0;
    std::vector<Taken> taken_;
    std::string sourceProblem_;
    std::vector<File> files_;
    std::vector<Frame> frames_;
    std::vector<Token> pushback_;
    std::vector<std::map<std::string, Value>> scopes_;
    long long tokensRead_ = 0;
    int macroDepth_ = 0;
    std::vector<std::string> libraryPaths_;
};

}  // namespace zs::pov
