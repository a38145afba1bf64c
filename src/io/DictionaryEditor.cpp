#include "io/DictionaryEditor.hpp"

#include <fstream>

#include <unistd.h>

#include "io/DictionaryParser.hpp"

namespace spherule {

namespace fs = std::filesystem;

std::vector<std::string> splitEntryPath(const std::string& entryPath)
{
    std::vector<std::string> parts;
    std::string part;
    for (const char c : entryPath) {
        if (c == '.' || c == '/') {
            parts.push_back(part);
            part.clear();
        } else {
            part += c;
        }
    }
    parts.push_back(part);
    for (const std::string& p : parts)
        if (p.empty()) throw Error("invalid entry path '" + entryPath + "' (expected a.b.c)");
    return parts;
}

namespace {

struct Resolution {
    const Dictionary* dict = nullptr;          // innermost existing dictionary on the path
    std::size_t consumed = 0;                  // path components resolved down to `dict`
    const DictionaryEntry* entry = nullptr;    // the entry itself, if it exists
    const DictionaryEntry* blocking = nullptr;  // a value where a dictionary is needed
};

std::string joinParts(const std::vector<std::string>& parts, std::size_t from, std::size_t to)
{
    std::string s;
    for (std::size_t i = from; i < to; ++i) s += (i > from ? "." : "") + parts[i];
    return s;
}

// Longest key first, so that a keyword containing a dot is found whole.
Resolution resolve(const Dictionary& dict, const std::vector<std::string>& parts, std::size_t from)
{
    for (std::size_t to = parts.size(); to > from; --to) {
        const DictionaryEntry* e = dict.impl().find(joinParts(parts, from, to));
        if (!e) continue;
        if (to == parts.size()) return {&dict, to, e, nullptr};
        if (e->dict) return resolve(*e->dict, parts, to);
        return {&dict, from, nullptr, e};
    }
    return {&dict, from, nullptr, nullptr};
}

void requireEditable(int fileIndex, const std::string& origin, const SourceLocation& where, const std::string& entry)
{
    if (fileIndex != 0)
        throw Error(where, entry, "not editable in this file: it is defined in the included file " + where.file);
    if (!origin.empty()) throw Error(where, entry, "not editable in this file: it comes from the macro " + origin);
}

Dictionary parseText(const std::string& text, const fs::path& file, const std::string& display)
{
    Dictionary dict;
    dict.impl().where = SourceLocation{display, 1, 0};
    parseDictionaryText(dict, text, display, file);
    return dict;
}

std::string padKeyword(const std::string& keyword)
{
    constexpr std::size_t width = 16;  // OpenFOAM's entry indentation
    return keyword + std::string(keyword.size() < width ? width - keyword.size() : 1, ' ');
}

bool isBlock(const std::string& value)
{
    const std::size_t first = value.find_first_not_of(" \t\n\r");
    return first != std::string::npos && value[first] == '{';
}

// The new entry `parts[k..]` = value, with sub-dictionaries for all but the last part.
std::string newEntryText(const std::vector<std::string>& parts, std::size_t k, const std::string& value,
                         const std::string& indent, bool multiline)
{
    const bool last = k + 1 == parts.size();
    if (!multiline) {
        if (last) return parts[k] + " " + value + (isBlock(value) ? "" : ";");
        return parts[k] + " { " + newEntryText(parts, k + 1, value, indent, false) + " }";
    }
    if (last) return indent + padKeyword(parts[k]) + value + (isBlock(value) ? "" : ";") + "\n";
    return indent + parts[k] + "\n" + indent + "{\n" + newEntryText(parts, k + 1, value, indent + "    ", true) + indent +
           "}\n";
}

}  // namespace

EntryLookup findEntry(const Dictionary& dict, const std::string& entryPath)
{
    const Resolution r = resolve(dict, splitEntryPath(entryPath), 0);
    if (!r.entry) return {};
    return {r.dict, r.entry->keyword};
}

DictionaryEditor::DictionaryEditor(const fs::path& file, const std::string& displayName)
    : DictionaryEditor(readFileText(file, SourceLocation{displayName.empty() ? file.string() : displayName, 0, 0}, ""),
                       file, displayName)
{
}

DictionaryEditor::DictionaryEditor(std::string text, const fs::path& file, const std::string& displayName)
    : file_(file),
      display_(displayName.empty() ? file.string() : displayName),
      text_(std::move(text)),
      dict_(parseText(text_, file_, display_))
{
}

std::optional<DictionaryEditor::Span> DictionaryEditor::valueSpan(const std::string& entryPath) const
{
    const Resolution r = resolve(dict_, splitEntryPath(entryPath), 0);
    if (!r.entry) return std::nullopt;
    requireEditable(r.entry->fileIndex, r.entry->origin, r.entry->where, entryPath);
    return Span{r.entry->valueBegin, r.entry->valueEnd};
}

void DictionaryEditor::set(const std::string& entryPath, const std::string& valueText)
{
    const std::vector<std::string> parts = splitEntryPath(entryPath);
    const Resolution r = resolve(dict_, parts, 0);
    std::string edited = text_;
    if (r.entry) {
        const DictionaryEntry& e = *r.entry;
        requireEditable(e.fileIndex, e.origin, e.where, entryPath);
        std::string replacement = valueText;
        if (e.dict && !isBlock(valueText)) replacement += ";";  // `{...}` had no ';' of its own
        if (e.valueBegin == e.valueEnd && e.valueBegin > 0 && edited[e.valueBegin - 1] != ' ' &&
            edited[e.valueBegin - 1] != '\t')
            replacement = " " + replacement;  // `key;` -> `key value;`
        edited.replace(e.valueBegin, e.valueEnd - e.valueBegin, replacement);
    } else {
        if (r.blocking)
            throw Error(r.blocking->where, joinPath(r.dict->path(), r.blocking->keyword),
                        "is not a dictionary, so " + entryPath + " cannot be created in it");
        const Dictionary::Impl& parent = r.dict->impl();
        requireEditable(parent.fileIndex, parent.origin, parent.where, parent.path);
        if (parent.closeBrace == noOffset) {
            // The top level: append at the end of the file.
            std::string addition = (!edited.empty() && edited.back() != '\n') ? "\n" : "";
            addition += newEntryText(parts, r.consumed, valueText, "", true);
            edited += addition;
        } else {
            const std::size_t close = parent.closeBrace;
            const std::size_t lineStart = edited.rfind('\n', close == 0 ? 0 : close - 1);
            const std::size_t from = lineStart == std::string::npos ? 0 : lineStart + 1;
            const std::string before = edited.substr(from, close - from);
            if (before.find_first_not_of(" \t\r") == std::string::npos) {
                // `}` on its own line: a new line above it, one level deeper.
                edited.insert(from, newEntryText(parts, r.consumed, valueText, before + "    ", true));
            } else {
                // `{ a 1; }` on one line: stay on that line.
                const std::string space = (edited[close - 1] == ' ' || edited[close - 1] == '\t') ? "" : " ";
                edited.insert(close, space + newEntryText(parts, r.consumed, valueText, "", false) + " ");
            }
        }
    }
    Dictionary reparsed = parseText(edited, file_, display_);
    text_ = std::move(edited);
    dict_ = std::move(reparsed);
}

void DictionaryEditor::write() const
{
    std::error_code ec;
    fs::path target = file_;
    if (fs::is_symlink(target, ec)) target = fs::canonical(file_, ec);
    const SourceLocation where{display_, 0, 0};
    const fs::path temporary =
        target.parent_path() / ("." + target.filename().string() + ".spheruleDict." + std::to_string(::getpid()) + ".tmp");
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) throw Error(where, "", "cannot write the temporary file '" + temporary.string() + "'");
        out.write(text_.data(), static_cast<std::streamsize>(text_.size()));
        out.close();
        if (!out) {
            fs::remove(temporary, ec);
            throw Error(where, "", "cannot write the temporary file '" + temporary.string() + "'");
        }
    }
    const fs::file_status status = fs::status(target, ec);
    if (!ec && fs::exists(status)) fs::permissions(temporary, status.permissions(), ec);
    fs::rename(temporary, target, ec);
    if (ec) {
        std::error_code ignored;
        fs::remove(temporary, ignored);
        throw Error(where, "", "cannot replace the file: " + ec.message());
    }
}

}  // namespace spherule
