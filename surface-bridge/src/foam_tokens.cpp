#include "surface_bridge/foam_tokens.hpp"

#include <array>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace surface_bridge {
namespace fs = std::filesystem;

std::string SourcePosition::describe() const
{
    return (file ? file->string() : std::string("<no file>")) + ":" + std::to_string(line);
}

InputError syntaxError(const SourcePosition& position, const std::string& problem)
{
    return InputError(position.describe() + ": " + problem);
}

namespace {

bool isSpace(char c)
{
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// Characters OpenFOAM's word::valid accepts inside a word.
bool isWordCharacter(char c)
{
    return !isSpace(c) && c != '"' && c != '\'' && c != '/' && c != ';' && c != '{' && c != '}';
}

bool isPunctuationCharacter(char c)
{
    return std::strchr(";()[]{}:,=+*/", c) != nullptr && c != '\0';
}

bool isNumberCharacter(char c)
{
    return (c >= '0' && c <= '9') || c == '+' || c == '-' || c == '.' || c == 'e' || c == 'E';
}

std::string formatValue(double value)
{
    std::array<char, 32> buffer;
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

// Elements of a contiguous List<T> compound, in scalars (or labels, bools).
struct ListElement
{
    const char* type;
    int components;
    enum class Storage { scalar, label, byte } storage;
};
constexpr std::array<ListElement, 9> contiguousElements{{
    {"scalar", 1, ListElement::Storage::scalar},
    {"vector", 3, ListElement::Storage::scalar},
    {"vector2D", 2, ListElement::Storage::scalar},
    {"sphericalTensor", 1, ListElement::Storage::scalar},
    {"symmTensor", 6, ListElement::Storage::scalar},
    {"tensor", 9, ListElement::Storage::scalar},
    {"label", 1, ListElement::Storage::label},
    {"bool", 1, ListElement::Storage::byte},
    {"char", 1, ListElement::Storage::byte},
}};

} // namespace

std::string FoamToken::canonical() const
{
    switch (kind)
    {
    case Kind::string:
    {
        std::string quoted = "\"";
        for (const char c : text)
            quoted += c == '"' ? std::string("\\\"") : std::string(1, c);
        return quoted + '"';
    }
    case Kind::variable:
        return "$" + text;
    case Kind::scalarList:
    {
        // Elements of several components (vector, tensor) in parentheses.
        const std::size_t components = count ? scalars.size() / count : 1;
        std::string list = "List<" + text + "> " + std::to_string(count) + "(";
        for (std::size_t i = 0; i < scalars.size(); ++i)
        {
            const bool first = i % components == 0, last = (i + 1) % components == 0;
            list += (i ? " " : "") + std::string(first && components > 1 ? "(" : "") + formatValue(scalars[i])
                  + (last && components > 1 ? ")" : "");
        }
        return list + ")";
    }
    case Kind::binaryList:
        return "List<" + text + "> " + std::to_string(count) + "(<" + std::to_string(bytes.size())
             + " bytes of binary data>)";
    default:
        return text;
    }
}

FoamTokenizer::FoamTokenizer(const fs::path& file) : file_(std::make_shared<const fs::path>(file))
{
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw InputError("cannot open '" + file.string() + "': check that the file exists and is readable");
    std::ostringstream contents;
    contents << in.rdbuf();
    text_ = contents.str();
    if (in.bad())
        throw InputError("cannot read '" + file.string() + "'");
    if (text_.compare(0, 2, "\x1f\x8b") == 0)
        throw InputError("'" + file.string()
                         + "' is compressed: surface-bridge reads uncompressed files; run the case with "
                           "`writeCompression off;` in system/controlDict, or gunzip the file");
}

void FoamTokenizer::readListsAsBinary(BinaryLayout layout)
{
    binary_ = layout;
}

bool FoamTokenizer::skipWhitespaceAndComments()
{
    while (at_ < text_.size())
    {
        const char c = text_[at_];
        if (isSpace(c))
        {
            line_ += c == '\n';
            ++at_;
        }
        else if (c == '/' && at_ + 1 < text_.size() && text_[at_ + 1] == '/')
        {
            while (at_ < text_.size() && text_[at_] != '\n')
                ++at_;
        }
        else if (c == '/' && at_ + 1 < text_.size() && text_[at_ + 1] == '*')
        {
            const SourcePosition start = position();
            const std::size_t end = text_.find("*/", at_ + 2);
            if (end == std::string::npos)
                throw syntaxError(start, "the comment /* opened here is never closed with */");
            for (std::size_t i = at_; i < end; ++i)
                line_ += text_[i] == '\n';
            at_ = end + 2;
        }
        else
            return true;
    }
    return false;
}

std::optional<FoamToken> FoamTokenizer::next()
{
    if (!skipWhitespaceAndComments())
        return std::nullopt;
    const char c = text_[at_];
    FoamToken token;
    if (c == '"')
        token = readString();
    else if (c == '$')
        token = readVariable();
    else if (c == '#' && at_ + 1 < text_.size() && text_[at_ + 1] == '{')
        throw syntaxError(position(), "a verbatim #{ ... #} block (code) is not read by surface-bridge: "
                                      "write the value itself");
    else if (c == '-' || c == '.' || (c >= '0' && c <= '9'))
        token = readNumber();
    else if (isPunctuationCharacter(c))
    {
        token = {FoamToken::Kind::punctuation, std::string(1, c), {}, {}, 0, position()};
        ++at_;
    }
    else if (c == '\'')
        throw syntaxError(position(), "unexpected ' (OpenFOAM quotes strings with \")");
    else
    {
        token = readWord();
        readCompound(token);
    }
    return token;
}

FoamToken FoamTokenizer::readString()
{
    const SourcePosition start = position();
    std::string contents;
    for (++at_; at_ < text_.size(); ++at_)
    {
        const char c = text_[at_];
        if (c == '"')
        {
            ++at_;
            return {FoamToken::Kind::string, contents, {}, {}, 0, start};
        }
        if (c == '\\' && at_ + 1 < text_.size() && (text_[at_ + 1] == '"' || text_[at_ + 1] == '\n'))
        {
            ++at_;
            if (text_[at_] == '\n')
                ++line_;
            else
                contents += '"';
            continue;
        }
        line_ += c == '\n';
        contents += c;
    }
    throw syntaxError(start, "the string opened here with \" is never closed");
}

FoamToken FoamTokenizer::readNumber()
{
    const SourcePosition start = position();
    const std::size_t begin = at_;
    while (at_ < text_.size() && isNumberCharacter(text_[at_]))
        ++at_;
    const std::string text = text_.substr(begin, at_ - begin);
    if (text == "-")
        return {FoamToken::Kind::punctuation, text, {}, {}, 0, start};
    char* end = nullptr;
    std::strtod(text.c_str(), &end);
    if (*end != '\0')
        throw syntaxError(start, "'" + text + "' is not a number");
    return {FoamToken::Kind::number, text, {}, {}, 0, start};
}

FoamToken FoamTokenizer::readWord()
{
    const SourcePosition start = position();
    const std::size_t begin = at_;
    int depth = 0;   // a word may hold balanced parentheses: div(phi,U)
    for (; at_ < text_.size() && isWordCharacter(text_[at_]); ++at_)
    {
        if (text_[at_] == '(')
            ++depth;
        else if (text_[at_] == ')')
        {
            if (depth == 0)
                break;   // the ')' closes a list the word is in
            --depth;
        }
    }
    if (depth > 0)
        throw syntaxError(start, "the word '" + text_.substr(begin, at_ - begin) + "' has an unclosed '('");
    return {FoamToken::Kind::word, text_.substr(begin, at_ - begin), {}, {}, 0, start};
}

FoamToken FoamTokenizer::readVariable()
{
    const SourcePosition start = position();
    ++at_;
    std::string name;
    if (at_ < text_.size() && text_[at_] == '{')
    {
        const std::size_t close = text_.find('}', at_);
        if (close == std::string::npos || text_.find('\n', at_) < close)
            throw syntaxError(start, "the variable ${ opened here has no closing }");
        name = text_.substr(at_ + 1, close - at_ - 1);
        at_ = close + 1;
    }
    else
    {
        name = readWord().text;
        if (at_ < text_.size() && text_[at_] == '/')
            throw syntaxError(start, "$" + name + "/... is a scoped variable, which surface-bridge does not "
                                     "expand: write the value or a plain $name of an enclosing dictionary");
    }
    if (name.empty())
        throw syntaxError(start, "a lone '$' (a variable needs a name: $name)");
    return {FoamToken::Kind::variable, name, {}, {}, 0, start};
}

FoamToken FoamTokenizer::expectToken(const std::string& what)
{
    const SourcePosition here = position();
    auto token = next();
    if (!token)
        throw syntaxError(here, "the file ends where " + what + " should follow");
    return *token;
}

std::size_t FoamTokenizer::readCount(const FoamToken& listType)
{
    const FoamToken count = expectToken("the size of " + listType.text);
    std::size_t value = 0;
    const auto [end, error] = std::from_chars(count.text.data(), count.text.data() + count.text.size(), value);
    if (count.kind != FoamToken::Kind::number || error != std::errc() || end != count.text.data() + count.text.size())
        throw syntaxError(count.position, listType.text + " must be followed by its size (a whole number), "
                                                          "found '" + count.canonical() + "'");
    return value;
}

// `List<T>` starts a compound: its size and its elements follow.
void FoamTokenizer::readCompound(FoamToken& token)
{
    const std::string& word = token.text;
    if (word.size() < 7 || word.compare(0, 5, "List<") != 0 || word.back() != '>')
        return;
    const std::string elementType = word.substr(5, word.size() - 6);
    const ListElement* element = nullptr;
    for (const ListElement& candidate : contiguousElements)
        if (elementType == candidate.type)
            element = &candidate;
    if (binary_)
    {
        if (!element)
            throw syntaxError(token.position, "a binary " + word + " is not read by surface-bridge (its elements "
                                              "are not plain numbers): convert the file with foamFormatConvert "
                                              "and writeFormat ascii");
        const int storage = element->storage == ListElement::Storage::scalar ? binary_->scalarBytes
                          : element->storage == ListElement::Storage::label  ? binary_->labelBytes
                                                                             : 1;
        token.kind = FoamToken::Kind::binaryList;
        token.text = elementType;
        token.count = readCount(token);
        readBinaryBlock(token, static_cast<std::size_t>(element->components * storage));
        if (element->storage == ListElement::Storage::scalar)
        {
            token.kind = FoamToken::Kind::scalarList;
            token.scalars.resize(token.count * static_cast<std::size_t>(element->components));
            std::memcpy(token.scalars.data(), token.bytes.data(), token.bytes.size());
            token.bytes.clear();
        }
        return;
    }
    if (elementType != "scalar")
        return;   // ascii elements of other types stay ordinary tokens
    const FoamToken listType = token;
    token.kind = FoamToken::Kind::scalarList;
    token.text = elementType;
    const std::size_t count = readCount(listType);
    const FoamToken open = expectToken("the '(' or '{' of " + word);
    auto number = [&](const FoamToken& value) {
        if (value.kind != FoamToken::Kind::number)
            throw syntaxError(value.position, "element " + std::to_string(token.scalars.size() + 1) + " of the "
                                              + word + " of size " + std::to_string(count) + " (from line "
                                              + std::to_string(listType.position.line) + ") is '"
                                              + value.canonical() + "', not a number");
        return std::strtod(value.text.c_str(), nullptr);
    };
    if (open.isPunctuation('{'))
    {
        token.count = count;
        token.scalars.assign(count, number(expectToken("the value of a uniform " + word)));
        if (!expectToken("'}'").isPunctuation('}'))
            throw syntaxError(open.position, "a uniform " + word + " holds one value in { }");
        return;
    }
    if (!open.isPunctuation('('))
        throw syntaxError(open.position, word + " " + std::to_string(count) + " must be followed by '(' or '{', "
                                         "found '" + open.canonical() + "'");
    token.count = count;
    token.scalars.reserve(count);
    while (true)
    {
        const FoamToken value = expectToken("the ')' of the " + word + " from line "
                                            + std::to_string(listType.position.line));
        if (value.isPunctuation(')'))
            break;
        token.scalars.push_back(number(value));
    }
    if (token.scalars.size() != count)
        throw syntaxError(listType.position, word + " says it has " + std::to_string(count) + " elements but holds "
                                             + std::to_string(token.scalars.size()));
}

void FoamTokenizer::readBinaryBlock(FoamToken& token, std::size_t elementBytes)
{
    token.bytes.clear();
    if (token.count == 0)
        return;   // OpenFOAM writes an empty binary list as its size alone
    const SourcePosition start = position();
    if (!skipWhitespaceAndComments() || text_[at_] != '(')
        throw syntaxError(start, "the binary " + token.text + " list of " + std::to_string(token.count)
                                 + " elements has no '(' before its data");
    ++at_;
    const std::size_t bytes = token.count * elementBytes;
    if (text_.size() - at_ < bytes)
        throw syntaxError(start, "the binary " + token.text + " list of " + std::to_string(token.count)
                                 + " elements (" + std::to_string(bytes) + " bytes) is cut off after "
                                 + std::to_string(text_.size() - at_) + " bytes: the file is truncated");
    token.bytes = text_.substr(at_, bytes);
    for (const char c : token.bytes)
        line_ += c == '\n';
    at_ += bytes;
    if (!skipWhitespaceAndComments() || text_[at_] != ')')
        throw syntaxError(start, "the binary " + token.text + " list of " + std::to_string(token.count)
                                 + " elements is not closed by ')' after its " + std::to_string(bytes)
                                 + " bytes: its size or the header's arch is wrong, or the file is damaged");
    ++at_;
}

} // namespace surface_bridge
