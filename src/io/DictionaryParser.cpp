// Reader of OpenFOAM-syntax dictionaries (CASES.md "Dictionary syntax"). A lexer turns
// bytes into tokens with line, column and byte offsets; a recursive-descent parser builds
// the entries, expanding #include and $macro as it goes (as OpenFOAM does: a macro sees
// the entries read before it).
#include "io/DictionaryParser.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

#include "core/Format.hpp"

namespace spherule {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------
// Shared helpers

const DictionaryEntry* Dictionary::Impl::find(std::string_view key) const
{
    const auto it = index.find(std::string(key));
    return it == index.end() ? nullptr : &entries[it->second];
}

namespace {

// "$name", the name cut for messages; appended piecewise (GCC 12 raises a false -Wrestrict on
// "$" + std::string).
std::string macroLabel(const std::string& name)
{
    std::string label = "$";
    label += abbreviate(name);
    return label;
}
bool isEditable(int fileIndex, const std::string& origin) { return fileIndex == 0 && origin.empty(); }
}  // namespace

void Dictionary::Impl::add(DictionaryEntry entry)
{
    const auto it = index.find(entry.keyword);
    if (it == index.end()) {
        index.emplace(entry.keyword, entries.size());
        entries.push_back(std::move(entry));
        return;
    }
    DictionaryEntry& existing = entries[it->second];
    if (existing.dict && entry.dict) {
        Impl& target = existing.dict->impl();
        Impl& source = entry.dict->impl();
        // Later text is where an editor should insert if the earlier one is not editable.
        if (!isEditable(target.fileIndex, target.origin) && isEditable(source.fileIndex, source.origin)) {
            target.fileIndex = source.fileIndex;
            target.origin = source.origin;
            target.closeBrace = source.closeBrace;
            existing.fileIndex = entry.fileIndex;
            existing.origin = entry.origin;
            existing.valueBegin = entry.valueBegin;
            existing.valueEnd = entry.valueEnd;
        }
        for (DictionaryEntry& child : source.entries) target.add(std::move(child));
        return;
    }
    existing = std::move(entry);
}

std::string joinPath(const std::string& parent, const std::string& key)
{
    return parent.empty() ? key : parent + "." + key;
}

void rebase(Dictionary& dict, const std::string& path)
{
    Dictionary::Impl& impl = dict.impl();
    impl.path = path;
    for (DictionaryEntry& e : impl.entries)
        if (e.dict) rebase(*e.dict, joinPath(path, e.keyword));
}

std::string readFileText(const fs::path& file, const SourceLocation& where, const std::string& entry)
{
    std::error_code ec;
    if (fs::is_directory(file, ec)) throw Error(where, entry, "'" + file.string() + "' is a directory, not a file");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(where, entry, "cannot open file '" + file.string() + "'");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throw Error(where, entry, "cannot read file '" + file.string() + "'");
    return buffer.str();
}

namespace {

// ---------------------------------------------------------------------------------------
// Lexer

struct RawToken {
    enum class Kind { word, string, number, punctuation, macro, directive, end };
    Kind kind = Kind::end;
    std::string text;  // punctuation: the character; macro: the name without '$'
    double number = 0;
    bool isInteger = false;
    int line = 0;
    int column = 0;
    int endLine = 0;
    int endColumn = 0;  // column just after the token
    std::size_t begin = 0;
    std::size_t end = 0;

    bool is(char c) const { return kind == Kind::punctuation && text[0] == c; }
};

bool isPunctuation(char c)
{
    return c == '(' || c == ')' || c == '{' || c == '}' || c == '[' || c == ']' || c == ';';
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }

// OpenFOAM number syntax: [+-] digits [. digits] [(e|E) [+-] digits], at least one digit.
bool parseNumber(const std::string& s, double& value, bool& isInteger)
{
    std::size_t i = 0;
    const std::size_t n = s.size();
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t digits = 0;
    while (i < n && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
    bool integer = true;
    if (i < n && s[i] == '.') {
        integer = false;
        ++i;
        while (i < n && s[i] >= '0' && s[i] <= '9') ++i, ++digits;
    }
    if (digits == 0) return false;
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        integer = false;
        ++i;
        if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
        std::size_t exponentDigits = 0;
        while (i < n && s[i] >= '0' && s[i] <= '9') ++i, ++exponentDigits;
        if (exponentDigits == 0) return false;
    }
    if (i != n) return false;
    const char* first = s.data() + (s[0] == '+' ? 1 : 0);
    const auto result = std::from_chars(first, s.data() + n, value);
    if (result.ec != std::errc() || result.ptr != s.data() + n) return false;
    isInteger = integer;
    return true;
}

class Lexer {
public:
    Lexer(const std::string& text, std::string file) : text_(text), file_(std::move(file)) {}

    std::string context;  // entry path named by lexical errors

    const std::string& file() const { return file_; }
    SourceLocation at(int line, int column) const { return SourceLocation{file_, line, column}; }
    SourceLocation at(const RawToken& t) const { return at(t.line, t.column); }

    const RawToken& peek()
    {
        if (!hasPeeked_) {
            peeked_ = scan();
            hasPeeked_ = true;
        }
        return peeked_;
    }

    RawToken next()
    {
        if (hasPeeked_) {
            hasPeeked_ = false;
            return std::move(peeked_);
        }
        return scan();
    }

private:
    const std::string& text_;
    std::string file_;
    std::size_t pos_ = 0;
    int line_ = 1;
    std::size_t lineStart_ = 0;
    RawToken peeked_;
    bool hasPeeked_ = false;

    char charAt(std::size_t i) const { return i < text_.size() ? text_[i] : '\0'; }
    int column() const { return static_cast<int>(pos_ - lineStart_) + 1; }
    void advance()
    {
        if (text_[pos_] == '\n') {
            ++line_;
            lineStart_ = pos_ + 1;
        }
        ++pos_;
    }
    bool atCommentStart() const
    {
        return charAt(pos_) == '/' && (charAt(pos_ + 1) == '/' || charAt(pos_ + 1) == '*');
    }
    bool atWordEnd() const
    {
        if (pos_ >= text_.size()) return true;
        const char c = text_[pos_];
        return isSpace(c) || isPunctuation(c) || c == '"' || atCommentStart();
    }

    void skipSpaceAndComments()
    {
        for (;;) {
            while (pos_ < text_.size() && isSpace(text_[pos_])) advance();
            if (charAt(pos_) == '/' && charAt(pos_ + 1) == '/') {
                while (pos_ < text_.size() && text_[pos_] != '\n') advance();
                continue;
            }
            if (charAt(pos_) == '/' && charAt(pos_ + 1) == '*') {
                const SourceLocation start = at(line_, column());
                advance();
                advance();
                for (;;) {
                    if (pos_ >= text_.size())
                        throw Error(start, context, "unterminated comment: '/*' has no closing '*/'");
                    if (text_[pos_] == '*' && charAt(pos_ + 1) == '/') {
                        advance();
                        advance();
                        break;
                    }
                    advance();
                }
                continue;
            }
            return;
        }
    }

    void finish(RawToken& t) const
    {
        t.end = pos_;
        t.endLine = line_;
        t.endColumn = column();
    }

    RawToken scan()
    {
        skipSpaceAndComments();
        RawToken t;
        t.line = line_;
        t.column = column();
        t.begin = pos_;
        if (pos_ >= text_.size()) {
            finish(t);
            return t;
        }
        const char c = text_[pos_];
        if (isPunctuation(c)) {
            t.kind = RawToken::Kind::punctuation;
            t.text = std::string(1, c);
            advance();
        } else if (c == '"') {
            scanString(t);
        } else if (c == '$') {
            scanMacro(t);
        } else {
            while (!atWordEnd()) {
                t.text += text_[pos_];
                advance();
            }
            if (c == '#')
                t.kind = RawToken::Kind::directive;
            else if (parseNumber(t.text, t.number, t.isInteger))
                t.kind = RawToken::Kind::number;
            else
                t.kind = RawToken::Kind::word;
        }
        finish(t);
        return t;
    }

    // OpenFOAM string rules: \" is a quote, backslash-newline continues the line (the newline
    // is kept), other backslashes are kept as written; a bare newline ends the line inside
    // the quotes, which is an error (it is how an unterminated string shows).
    void scanString(RawToken& t)
    {
        t.kind = RawToken::Kind::string;
        const SourceLocation start = at(t);
        advance();
        for (;;) {
            if (pos_ >= text_.size())
                throw Error(start, context, "unterminated string: the file ends inside the quotes");
            const char ch = text_[pos_];
            if (ch == '\\' && charAt(pos_ + 1) == '"') {
                t.text += '"';
                advance();
                advance();
            } else if (ch == '\\' && charAt(pos_ + 1) == '\n') {
                t.text += '\n';
                advance();
                advance();
            } else if (ch == '\\' && charAt(pos_ + 1) == '\\') {
                t.text += "\\\\";
                advance();
                advance();
            } else if (ch == '"') {
                advance();
                return;
            } else if (ch == '\n') {
                throw Error(start, context,
                            "unterminated string: the line ends inside the quotes (end a line with '\\' to continue it)");
            } else {
                t.text += ch;
                advance();
            }
        }
    }

    void scanMacro(RawToken& t)
    {
        t.kind = RawToken::Kind::macro;
        const SourceLocation start = at(t);
        advance();  // '$'
        if (charAt(pos_) == '{') {
            advance();
            while (pos_ < text_.size() && text_[pos_] != '}' && text_[pos_] != '\n') {
                t.text += text_[pos_];
                advance();
            }
            if (charAt(pos_) != '}') throw Error(start, context, "unterminated '${': no closing '}'");
            advance();
        } else {
            while (!atWordEnd()) {
                t.text += text_[pos_];
                advance();
            }
        }
        if (t.text.empty()) throw Error(start, context, "'$' without a macro name");
    }
};

std::string describe(const RawToken& t)
{
    switch (t.kind) {
    case RawToken::Kind::string: return "\"" + t.text + "\"";
    case RawToken::Kind::macro: return macroLabel(t.text);
    case RawToken::Kind::end: return "the end of the file";
    default: return t.text;
    }
}

Token toToken(const RawToken& raw, const SourceLocation& where)
{
    Token t;
    switch (raw.kind) {
    case RawToken::Kind::string: t.kind = Token::Kind::string; break;
    case RawToken::Kind::number: t.kind = Token::Kind::number; break;
    case RawToken::Kind::punctuation: t.kind = Token::Kind::punctuation; break;
    default: t.kind = Token::Kind::word; break;
    }
    t.text = raw.text;
    t.number = raw.number;
    t.isInteger = raw.isInteger;
    t.where = where;
    return t;
}

bool isOpener(const Token& t) { return t.kind == Token::Kind::punctuation && (t.text == "(" || t.text == "["); }
bool isCloser(const Token& t) { return t.kind == Token::Kind::punctuation && (t.text == ")" || t.text == "]"); }

// Items at the outer level of a (balanced) token sequence: a list is one item, and so is a
// counted list `3(a b c)` together with its count.
long long countItems(const std::vector<Token>& tokens)
{
    long long items = 0;
    int depth = 0;
    for (std::size_t i = 0; i < tokens.size(); ++i) {
        const Token& t = tokens[i];
        if (isOpener(t)) {
            const bool counted = i > 0 && tokens[i - 1].kind == Token::Kind::number && tokens[i - 1].isInteger;
            if (depth == 0 && !counted) ++items;
            ++depth;
        } else if (isCloser(t)) {
            --depth;
        } else if (depth == 0) {
            ++items;
        }
    }
    return items;
}

void markOrigin(Dictionary& dict, const std::string& origin)
{
    Dictionary::Impl& impl = dict.impl();
    if (impl.origin.empty()) impl.origin = origin;
    for (DictionaryEntry& e : impl.entries) {
        if (e.origin.empty()) e.origin = origin;
        if (e.dict) markOrigin(*e.dict, origin);
    }
}

constexpr int maxDictionaryDepth = 100;
constexpr std::size_t maxListDepth = 1000;
constexpr std::size_t maxIncludeDepth = 32;
constexpr std::size_t maxValueTokens = 200'000;  // stops macro doubling from exhausting memory

// ---------------------------------------------------------------------------------------
// Parser

class Parser {
public:
    explicit Parser(Dictionary::Impl& root) { scopes_.push_back(&root); }

    void parseTop(const std::string& text, const std::string& displayName, const fs::path& file)
    {
        Source source;
        source.display = displayName;
        source.directory = file.empty() ? fs::path(displayName).parent_path() : file.parent_path();
        std::error_code ec;
        const fs::path identity = file.empty() ? fs::path() : fs::weakly_canonical(file, ec);
        chain_.push_back({identity, displayName});
        Lexer lexer(text, displayName);
        parseBody(lexer, source, *scopes_.back(), 0, nullptr);
    }

private:
    struct Source {
        std::string display;
        fs::path directory;  // #include base
        int fileIndex = 0;
    };
    struct ChainLink {
        fs::path identity;
        std::string display;
    };

    std::vector<Dictionary::Impl*> scopes_;  // enclosing dictionaries, innermost last
    std::vector<ChainLink> chain_;          // files being read, for include loops
    int fileCount_ = 0;

    // The ENTRY part of the errors between entries: the dictionary's path, or at the top of a
    // file (no enclosing entry) the entry just read, where the damage usually is (a '}' too many
    // after it).
    static std::string betweenEntries(const Dictionary::Impl& dict, const std::string& previous)
    {
        if (!dict.path.empty() || previous.empty()) return dict.path;
        return "after " + previous;
    }

    void parseBody(Lexer& lexer, const Source& source, Dictionary::Impl& dict, int depth, const RawToken* open)
    {
        std::string previous;  // the keyword of the last entry of this body
        for (;;) {
            const std::string context = betweenEntries(dict, previous);
            lexer.context = context;
            RawToken t = lexer.next();
            if (t.kind == RawToken::Kind::end) {
                if (open)
                    throw Error(lexer.at(*open), dict.path,
                                "'{' opened here is never closed (reached the end of the file)");
                return;
            }
            if (t.is('}')) {
                if (open) {
                    dict.closeBrace = t.begin;
                    return;
                }
                throw Error(lexer.at(t), context, "unexpected '}' with no matching '{'");
            }
            if (t.is(';')) continue;  // an empty statement
            if (t.kind == RawToken::Kind::directive) {
                directive(t, lexer, source, dict, depth, context);
                continue;
            }
            if (t.kind == RawToken::Kind::macro) {
                mergeMacro(t, lexer, dict, context);
                continue;
            }
            if (t.kind == RawToken::Kind::punctuation)
                throw Error(lexer.at(t), context, "expected a keyword, found '" + t.text + "'");
            entry(t, lexer, source, dict, depth);
            previous = t.text;
        }
    }

    void entry(const RawToken& keyword, Lexer& lexer, const Source& source, Dictionary::Impl& dict, int depth)
    {
        DictionaryEntry e;
        e.keyword = keyword.text;
        e.keywordQuoted = keyword.kind == RawToken::Kind::string;
        e.where = lexer.at(keyword);
        e.fileIndex = source.fileIndex;
        const std::string path = joinPath(dict.path, e.keyword);
        lexer.context = path;
        if (lexer.peek().is('{')) {
            const RawToken open = lexer.next();
            if (depth >= maxDictionaryDepth)
                throw Error(lexer.at(open), path, "dictionaries nested too deeply");
            Dictionary sub;
            Dictionary::Impl& impl = sub.impl();
            impl.path = path;
            impl.where = e.where;
            impl.fileIndex = source.fileIndex;
            scopes_.push_back(&impl);
            parseBody(lexer, source, impl, depth + 1, &open);
            scopes_.pop_back();
            e.valueBegin = open.begin;
            e.valueEnd = impl.closeBrace + 1;
            e.dict = std::move(sub);
        } else {
            value(e, keyword, lexer, path);
        }
        dict.add(std::move(e));
    }

    struct OpenBracket {
        RawToken token;
        bool counted = false;
        long long declared = 0;
        long long items = 0;
        RawToken count;
    };

    static Error unclosed(const Lexer& lexer, const OpenBracket& o, const std::string& path, const std::string& reached)
    {
        return Error(lexer.at(o.token), path, "'" + o.token.text + "' opened here is never closed (reached " + reached + ")");
    }

    static std::string lineOf(const RawToken& t) { return "line " + std::to_string(t.line); }

    // The tokens up to ';'. A keyword-like word at the start of a later line means the
    // ';' is missing: reported at the end of the entry that lacks it, not where the damage
    // shows up later.
    void value(DictionaryEntry& e, const RawToken& keyword, Lexer& lexer, const std::string& path)
    {
        std::vector<OpenBracket> stack;
        bool haveValue = false;
        bool lastIsCount = false;  // last token could be the count of a counted list
        bool lastIsNegativeCount = false;  // ... or was a negative integer, which no count can be
        RawToken last;
        std::size_t begin = noOffset;
        const auto missingSemicolon = [&] {
            return Error(lexer.at(last.endLine, last.endColumn), path, "missing ';' at the end of the entry");
        };
        const auto missingValue = [&] {
            return Error(lexer.at(keyword), path, "missing value and ';' after the keyword");
        };
        for (;;) {
            RawToken t = lexer.next();
            if (t.kind == RawToken::Kind::end) {
                if (!stack.empty()) throw unclosed(lexer, stack.back(), path, "the end of the file");
                if (haveValue) throw missingSemicolon();
                throw missingValue();
            }
            if (t.is(';')) {
                if (!stack.empty()) throw unclosed(lexer, stack.back(), path, "';' at " + lineOf(t));
                if (begin == noOffset) begin = t.begin;
                e.valueBegin = begin;
                e.valueEnd = haveValue ? last.end : t.begin;
                return;
            }
            if (t.is('{') || t.is('}')) {
                if (!stack.empty()) {
                    if (t.is('}')) throw unclosed(lexer, stack.back(), path, "'}' at " + lineOf(t));
                    throw Error(lexer.at(t), path, "a dictionary '{' cannot appear inside a list");
                }
                if (haveValue) throw missingSemicolon();
                throw missingValue();
            }
            const bool keywordLike = t.kind == RawToken::Kind::word || t.kind == RawToken::Kind::macro ||
                                     t.kind == RawToken::Kind::directive;
            if (stack.empty() && haveValue && keywordLike && t.line > last.endLine) throw missingSemicolon();
            if (t.kind == RawToken::Kind::directive)
                throw Error(lexer.at(t), path, "unsupported directive '" + t.text + "' inside a value");
            if (begin == noOffset) begin = t.begin;

            const SourceLocation where = lexer.at(t);
            if (t.is('(') || t.is('[')) {
                if (stack.size() >= maxListDepth) throw Error(where, path, "lists nested too deeply");
                OpenBracket o;
                o.token = t;
                if (t.is('(') && lastIsNegativeCount)
                    throw Error(lexer.at(last), path,
                                "counted list with the negative count " + last.text + " (a count is 0 or more)");
                if (t.is('(') && lastIsCount) {
                    o.counted = true;
                    o.declared = static_cast<long long>(last.number);
                    o.count = last;
                } else if (!stack.empty()) {
                    ++stack.back().items;
                }
                stack.push_back(std::move(o));
                e.tokens.push_back(toToken(t, where));
            } else if (t.is(')') || t.is(']')) {
                const char opener = t.is(')') ? '(' : '[';
                if (stack.empty())
                    throw Error(where, path, "unexpected '" + t.text + "' with no matching '" + opener + "'");
                const OpenBracket& o = stack.back();
                if (o.token.text[0] != opener)
                    throw Error(where, path, "'" + t.text + "' does not match the '" + o.token.text + "' at " + lineOf(o.token));
                if (o.counted && o.items != o.declared)
                    throw Error(lexer.at(o.count), path,
                                "counted list declares " + std::to_string(o.declared) + " elements but has " +
                                    std::to_string(o.items));
                stack.pop_back();
                e.tokens.push_back(toToken(t, where));
            } else if (t.kind == RawToken::Kind::macro) {
                const DictionaryEntry& m = lookupMacro(t, lexer, path);
                if (m.dict) {
                    const RawToken& following = lexer.peek();
                    if (!haveValue && stack.empty() && following.line > t.endLine &&
                        (following.kind == RawToken::Kind::word || following.kind == RawToken::Kind::end ||
                         following.is('}'))) {
                        last = t;
                        throw missingSemicolon();
                    }
                    if (haveValue || !stack.empty() || !following.is(';'))
                        throw Error(where, path, macroLabel(t.text) + " is a dictionary: it can only be the whole value (keyword $" +
                                                     t.text + ";)");
                    lexer.next();  // the ';'
                    e.dict = *m.dict;
                    rebase(*e.dict, path);
                    markOrigin(*e.dict, macroLabel(t.text));
                    e.valueBegin = t.begin;
                    e.valueEnd = t.end;
                    e.dict->impl().where = e.where;
                    return;
                }
                if (e.tokens.size() + m.tokens.size() > maxValueTokens)
                    throw Error(where, path, "value too large after expanding $" + t.text);
                if (!stack.empty()) stack.back().items += countItems(m.tokens);
                for (Token token : m.tokens) {
                    token.where = where;  // errors point at the use, which names this entry
                    e.tokens.push_back(std::move(token));
                }
            } else {
                if (!stack.empty()) ++stack.back().items;
                e.tokens.push_back(toToken(t, where));
            }
            lastIsCount = t.kind == RawToken::Kind::number && t.isInteger && t.text[0] != '-' && t.text[0] != '+';
            lastIsNegativeCount = t.kind == RawToken::Kind::number && t.isInteger && t.text[0] == '-';
            haveValue = true;
            last = std::move(t);
        }
    }

    // `$name` (current scope, then enclosing ones), `$a.b` (a path), `$..name` (one scope
    // up per extra dot), `$:a.b` (from the top), `${...}` for any of these.
    const DictionaryEntry& lookupMacro(const RawToken& t, const Lexer& lexer, const std::string& path) const
    {
        std::string_view name = t.text;
        std::ptrdiff_t scope = static_cast<std::ptrdiff_t>(scopes_.size()) - 1;
        if (!name.empty() && name[0] == ':') {
            scope = 0;
            name.remove_prefix(1);
        } else if (!name.empty() && name[0] == '.') {
            name.remove_prefix(1);
            while (!name.empty() && name[0] == '.') {
                name.remove_prefix(1);
                --scope;
                if (scope < 0)
                    throw Error(lexer.at(t), path, macroLabel(t.text) + ": there is no enclosing dictionary that far up");
            }
        }
        if (name.empty()) throw Error(lexer.at(t), path, "'$" + abbreviate(t.text) + "' names no entry");
        for (std::ptrdiff_t s = scope; s >= 0; --s) {
            if (const DictionaryEntry* e = resolve(*scopes_[static_cast<std::size_t>(s)], name)) return *e;
        }
        throw Error(lexer.at(t), path, "undefined macro $" + t.text);
    }

    // A dotted (or slashed) path below `dict`; a key containing the separator is tried whole first.
    static const DictionaryEntry* resolve(const Dictionary::Impl& dict, std::string_view name)
    {
        if (const DictionaryEntry* e = dict.find(name)) return e;
        for (std::size_t cut = name.find_last_of("./"); cut != std::string_view::npos && cut > 0;
             cut = name.find_last_of("./", cut - 1)) {
            const DictionaryEntry* head = dict.find(name.substr(0, cut));
            if (head && head->dict) {
                if (const DictionaryEntry* e = resolve(head->dict->impl(), name.substr(cut + 1))) return e;
            }
        }
        return nullptr;
    }

    // `$dict;` alone: the entries of that dictionary are merged here (OpenFOAM behaviour).
    void mergeMacro(const RawToken& t, Lexer& lexer, Dictionary::Impl& dict, const std::string& context)
    {
        const DictionaryEntry& m = lookupMacro(t, lexer, context);
        if (!m.dict)
            throw Error(lexer.at(t), context,
                        macroLabel(t.text) + " is not a dictionary: only a dictionary macro can stand alone as an entry");
        Dictionary copy = *m.dict;  // the source may live in `dict` itself
        rebase(copy, dict.path);
        markOrigin(copy, macroLabel(t.text));
        for (DictionaryEntry& e : copy.impl().entries) dict.add(std::move(e));
    }

    void directive(const RawToken& t, Lexer& lexer, const Source& source, Dictionary::Impl& dict, int depth,
                   const std::string& context)
    {
        const bool optional = t.text == "#includeIfPresent" || t.text == "#sinclude";
        if (t.text != "#include" && !optional)
            throw Error(lexer.at(t), context, "unsupported directive '" + abbreviate(t.text) + "'");
        const RawToken name = lexer.next();
        if (name.kind != RawToken::Kind::string)
            throw Error(lexer.at(name), context, t.text + " expects a quoted file name, found '" + abbreviate(describe(name)) + "'");
        if (name.text.empty()) throw Error(lexer.at(name), context, t.text + " with an empty file name");

        const fs::path written(name.text);
        const fs::path file = written.is_absolute() ? written : source.directory / written;
        std::string display = written.is_absolute() ? name.text
                                                    : (fs::path(source.display).parent_path() / written).lexically_normal().string();
        std::error_code ec;
        if (!fs::is_regular_file(file, ec)) {
            if (optional) return;
            throw Error(lexer.at(t), context, "cannot open include file \"" + abbreviate(name.text) + "\" (looked for " + file.string() + ")");
        }
        const fs::path identity = fs::weakly_canonical(file, ec);
        for (const ChainLink& link : chain_) {
            if (!link.identity.empty() && link.identity == identity) {
                std::string loop;
                for (const ChainLink& l : chain_) loop += l.display + " -> ";
                throw Error(lexer.at(t), context, "include loop: " + loop + display);
            }
        }
        if (chain_.size() > maxIncludeDepth) throw Error(lexer.at(t), context, "includes nested too deeply");
        const std::string text = readFileText(file, lexer.at(t), context);

        Source included;
        included.display = display;
        included.directory = file.parent_path();
        included.fileIndex = ++fileCount_;
        chain_.push_back({identity, display});
        Lexer sub(text, display);
        parseBody(sub, included, dict, depth, nullptr);
        chain_.pop_back();
    }
};

}  // namespace

void parseDictionaryText(Dictionary& into, const std::string& text, const std::string& displayName,
                         const fs::path& file)
{
    Parser parser(into.impl());
    parser.parseTop(text, displayName, file);
}

}  // namespace spherule
