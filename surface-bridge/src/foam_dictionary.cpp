#include "surface_bridge/foam_dictionary.hpp"

#include <cctype>
#include <cstdlib>
#include <regex>

namespace surface_bridge {
namespace fs = std::filesystem;

const FoamEntry* FoamDictionary::find(const std::string& keyword) const
{
    for (const FoamEntry& entry : entries)
        if (!entry.isPattern && entry.keyword == keyword)
            return &entry;
    for (auto entry = entries.rbegin(); entry != entries.rend(); ++entry)
        if (entry->isPattern && std::regex_match(keyword, std::regex(entry->keyword, std::regex::extended)))
            return &*entry;
    return nullptr;
}

const FoamEntry& FoamDictionary::require(const std::string& keyword, const std::string& meaning) const
{
    if (const FoamEntry* entry = find(keyword))
        return *entry;
    throw syntaxError(position, "no entry " + keyword + " (" + meaning + ") in the dictionary that starts here");
}

std::string FoamEntry::valueText() const
{
    std::string text;
    for (const FoamToken& token : value)
        text += (text.empty() ? "" : " ") + token.canonical();
    return text;
}

namespace {

// Includes nested deeper than this are a loop (a file including itself).
constexpr int maxIncludeDepth = 32;

// The dictionaries around the one being read, innermost last: where $name
// is looked up.
using Scopes = std::vector<const FoamDictionary*>;

// Adds an entry as OpenFOAM's default #inputMode merge does.
void addEntry(FoamDictionary& dictionary, FoamEntry entry)
{
    for (FoamEntry& existing : dictionary.entries)
    {
        if (existing.keyword != entry.keyword || existing.isPattern != entry.isPattern)
            continue;
        if (existing.dictionary && entry.dictionary)
            for (FoamEntry& inner : entry.dictionary->entries)
                addEntry(*existing.dictionary, std::move(inner));
        else
            existing = std::move(entry);
        return;
    }
    dictionary.entries.push_back(std::move(entry));
}

// $VAR and ${VAR} of the environment in an #include path.
std::string expandEnvironment(const std::string& text, const SourcePosition& position)
{
    std::string result;
    for (std::size_t at = 0; at < text.size();)
    {
        if (text[at] != '$')
        {
            result += text[at++];
            continue;
        }
        std::size_t begin = at + 1, end = begin;
        if (begin < text.size() && text[begin] == '{')
        {
            end = text.find('}', begin);
            if (end == std::string::npos)
                throw syntaxError(position, "the path \"" + text + "\" has a ${ without its }");
            ++begin;
        }
        else
            while (end < text.size() && (std::isalnum(static_cast<unsigned char>(text[end])) || text[end] == '_'))
                ++end;
        const std::string name = text.substr(begin, end - begin);
        const char* value = name.empty() ? nullptr : std::getenv(name.c_str());
        if (!value)
            throw syntaxError(position, "the path \"" + text + "\" names the environment variable $" + name
                                        + ", which is not set here"
                                        + (name == "FOAM_CASE" ? " (OpenFOAM sets it for the case it runs on): "
                                                                 "write the path relative to this file"
                                                               : " (source etc/bashrc?)"));
        result += value;
        at = end + (text[at + 1] == '{' ? 1 : 0);
    }
    return result;
}

class Parser
{
public:
    explicit Parser(FoamTokenizer& tokens, int includeDepth = 0) : tokens_(tokens), includeDepth_(includeDepth) {}

    // Entries up to the end of the file (closing = false) or up to the '}'
    // that closes the dictionary (closing = true).
    void readEntries(FoamDictionary& into, Scopes scopes, bool closing)
    {
        scopes.push_back(&into);
        while (auto token = tokens_.next())
        {
            if (token->isPunctuation('}'))
            {
                if (!closing)
                    throw syntaxError(token->position, "a '}' that closes no dictionary");
                return;
            }
            readEntry(*token, into, scopes);
        }
        if (closing)
            throw syntaxError(into.position, "the dictionary opened here with '{' is never closed with '}'");
    }

    // One entry that starts with `first`.
    void readEntry(const FoamToken& first, FoamDictionary& into, const Scopes& scopes)
    {
        if (first.kind == FoamToken::Kind::word && first.text[0] == '#')
            return readDirective(first, into, scopes);
        if (first.kind == FoamToken::Kind::variable)
            throw syntaxError(first.position, "$" + first.text + " in place of an entry (copying a dictionary's "
                                              "entries) is not read by surface-bridge: write the entries");
        if (first.kind != FoamToken::Kind::word && first.kind != FoamToken::Kind::string)
            throw syntaxError(first.position, "expected a keyword, found '" + first.canonical() + "'");
        const bool isPattern = first.kind == FoamToken::Kind::string;
        if (isPattern)
            try
            {
                std::regex(first.text, std::regex::extended);
            }
            catch (const std::regex_error& error)
            {
                throw syntaxError(first.position, "the quoted keyword \"" + first.text + "\" is not a valid "
                                                  "regular expression (" + error.what() + ")");
            }

        FoamEntry entry{first.text, isPattern, first.position, {}, std::nullopt};
        auto second = tokens_.next();
        if (second && second->isPunctuation('{'))
        {
            entry.dictionary = FoamDictionary{{}, second->position};
            readEntries(*entry.dictionary, scopes, true);
        }
        else
            entry.value = readValue(entry, std::move(second), scopes);
        addEntry(into, std::move(entry));
    }

    // The tokens of a primitive entry up to its ';', with $variables expanded.
    std::vector<FoamToken> readValue(const FoamEntry& entry, std::optional<FoamToken> token, const Scopes& scopes)
    {
        std::vector<FoamToken> value;
        std::vector<FoamToken> open;   // unclosed ( [ {
        for (; token; token = tokens_.next())
        {
            if (token->isPunctuation(';') && open.empty())
                return value;
            if (token->kind == FoamToken::Kind::punctuation && (token->text == "(" || token->text == "["
                                                                 || token->text == "{"))
                open.push_back(*token);
            else if (token->kind == FoamToken::Kind::punctuation && (token->text == ")" || token->text == "]"
                                                                      || token->text == "}"))
            {
                const char expected = open.empty() ? '\0' : open.back().text == "(" ? ')'
                                                          : open.back().text == "[" ? ']' : '}';
                if (token->text[0] != expected)
                {
                    if (token->text == "}" && open.empty())
                        throw syntaxError(entry.position, "the entry " + entry.keyword + " has no ';' before the "
                                                          "'}' on line " + std::to_string(token->position.line));
                    throw syntaxError(token->position, "'" + token->text + "' in the value of " + entry.keyword
                                                       + (open.empty() ? " closes nothing"
                                                                       : " does not match the '" + open.back().text
                                                                             + "' on line "
                                                                             + std::to_string(open.back().position.line)));
                }
                open.pop_back();
            }
            if (token->kind == FoamToken::Kind::word && token->text[0] == '#')
                throw syntaxError(token->position, token->text + " in the value of " + entry.keyword + " (line "
                                                   + std::to_string(entry.position.line) + "): a ';' missing before "
                                                   "it, or a directive surface-bridge does not evaluate (write the "
                                                   "value itself)");
            if (token->kind == FoamToken::Kind::variable)
            {
                const std::vector<FoamToken>& expansion = lookUp(*token, scopes);
                value.insert(value.end(), expansion.begin(), expansion.end());
                continue;
            }
            value.push_back(std::move(*token));
        }
        throw syntaxError(entry.position, "the entry " + entry.keyword + " has no ';' before the end of the file");
    }

    const std::vector<FoamToken>& lookUp(const FoamToken& variable, const Scopes& scopes)
    {
        const std::string& name = variable.text;
        const bool scoped = name[0] == ':' || name[0] == '^' || name[0] == '.';
        if (!scoped)
            for (auto scope = scopes.rbegin(); scope != scopes.rend(); ++scope)
                if (const FoamEntry* entry = (*scope)->find(name))
                {
                    if (entry->dictionary)
                        throw syntaxError(variable.position, "$" + name + " names the sub-dictionary on line "
                                                             + std::to_string(entry->position.line)
                                                             + ", not a value: surface-bridge expands values only");
                    return entry->value;
                }
        throw syntaxError(variable.position,
                          scoped || name.find('.') != std::string::npos
                              ? "$" + name + " is a scoped variable, which surface-bridge does not expand: "
                                             "write the value or a plain $name of an enclosing dictionary"
                              : "$" + name + ": no entry " + name + " before it in this dictionary or an "
                                             "enclosing one (surface-bridge does not expand environment "
                                             "variables in values)");
    }

    void readDirective(const FoamToken& directive, FoamDictionary& into, const Scopes& scopes)
    {
        const bool optional = directive.text == "#includeIfPresent";
        if (directive.text != "#include" && !optional)
            throw syntaxError(directive.position, "the directive " + directive.text + " is not read by "
                                                  "surface-bridge (it reads #include and #includeIfPresent): "
                                                  "write its result in the file");
        const auto name = tokens_.next();
        if (!name || name->kind != FoamToken::Kind::string)
            throw syntaxError(directive.position, directive.text + " must be followed by a file name in quotes");
        fs::path file = expandEnvironment(name->text, name->position);
        if (file.is_relative())
            file = (directive.position.file->parent_path() / file).lexically_normal();
        if (!fs::exists(file))
        {
            if (optional)
                return;
            throw syntaxError(directive.position, directive.text + " \"" + name->text + "\": there is no file "
                                                  + file.string());
        }
        if (includeDepth_ >= maxIncludeDepth)
            throw syntaxError(directive.position, "#include nested " + std::to_string(maxIncludeDepth)
                                                  + " deep: a file includes itself");
        FoamTokenizer included(file);
        Parser(included, includeDepth_ + 1).readIncludedEntries(into, scopes);
    }

    // An included file's entries, straight into the including dictionary
    // (the innermost of `scopes`), without the included file's own header.
    void readIncludedEntries(FoamDictionary& into, const Scopes& scopes)
    {
        while (auto token = tokens_.next())
        {
            if (token->isPunctuation('}'))
                throw syntaxError(token->position, "a '}' that closes no dictionary of this included file");
            FoamDictionary skipped{{}, token->position};
            const bool header = token->kind == FoamToken::Kind::word && token->text == "FoamFile";
            readEntry(*token, header ? skipped : into, scopes);
        }
    }

private:
    FoamTokenizer& tokens_;
    int includeDepth_;
};

// The layout of a binary file's numbers from its header's arch
// ("LSB;label=32;scalar=64"; OpenFOAM's own default without it).
BinaryLayout binaryLayout(const FoamDictionary& header)
{
    BinaryLayout layout;
    const FoamEntry* arch = header.find("arch");
    if (!arch)
        return layout;
    const std::string text = arch->value.size() == 1 ? arch->value[0].text : arch->valueText();
    auto refuse = [&](const std::string& why) {
        return syntaxError(arch->position, "arch \"" + text + "\": " + why);
    };
    if (text.find("MSB") != std::string::npos)
        throw refuse("big-endian binary data is not read: convert with foamFormatConvert on the machine that wrote it");
    auto bits = [&](const std::string& key, int fallback) {
        const std::size_t at = text.find(key + "=");
        return at == std::string::npos ? fallback : std::atoi(text.c_str() + at + key.size() + 1);
    };
    const int labelBits = bits("label", 32), scalarBits = bits("scalar", 64);
    if (labelBits != 32 && labelBits != 64)
        throw refuse("labels of " + std::to_string(labelBits) + " bits are not read (32 or 64)");
    if (scalarBits != 64)
        throw refuse("only 64-bit scalars are read: run the case with OpenFOAM's double precision, or "
                     "writeFormat ascii");
    layout.labelBytes = labelBits / 8;
    layout.scalarBytes = scalarBits / 8;
    return layout;
}

} // namespace

FoamFile readFoamFile(const fs::path& file)
{
    FoamTokenizer tokens(file);
    FoamFile result{file, {{}, tokens.position()}, {{}, tokens.position()}};
    Parser parser(tokens);
    auto first = tokens.next();
    if (first && first->kind == FoamToken::Kind::word && first->text == "FoamFile")
    {
        FoamDictionary holder{{}, first->position};
        parser.readEntry(*first, holder, {&holder});
        const FoamEntry& header = holder.entries.front();
        if (!header.dictionary)
            throw syntaxError(header.position, "FoamFile must be a dictionary { version 2.0; format ascii; ... }");
        result.header = *header.dictionary;
        if (const FoamEntry* format = result.header.find("format"))
        {
            const std::string name = format->valueText();
            if (name == "binary")
                tokens.readListsAsBinary(binaryLayout(result.header));
            else if (name != "ascii")
                throw syntaxError(format->position, "format " + name + ": OpenFOAM writes ascii or binary");
        }
        first = tokens.next();
    }
    if (first)
        parser.readEntry(*first, result.body, {&result.body});
    parser.readEntries(result.body, {}, false);
    return result;
}

} // namespace surface_bridge
