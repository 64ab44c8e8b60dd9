// tool_header.cpp — the tool file's comment header (tool_header.h): @weight and @param lines.
#include "polyvox/yggdrasil/tool_header.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>

#include "polyvox/core/json_input.h"

namespace pv {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

// The line's text after `//` and its leading blanks; false for a line that is no `//` comment.
bool comment_text(const std::string& line, std::string& text) {
    size_t at = 0;
    while (at < line.size() && is_space(line[at])) ++at;
    if (line.compare(at, 2, "//") != 0) return false;
    at += 2;
    while (at < line.size() && is_space(line[at])) ++at;
    size_t end = line.size();
    while (end > at && is_space(line[end - 1])) --end;
    text = line.substr(at, end - at);
    return true;
}

bool is_blank(const std::string& line) {
    for (char c : line)
        if (!is_space(c)) return false;
    return true;
}

// The next blank-separated word of `text` from `at` (empty at the end); `at` moves past it.
std::string next_word(const std::string& text, size_t& at) {
    while (at < text.size() && is_space(text[at])) ++at;
    const size_t start = at;
    while (at < text.size() && !is_space(text[at])) ++at;
    return text.substr(start, at - start);
}

bool valid_param_name(const std::string& name) {
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
    for (char c : name)
        if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
    return true;
}

// The message's "what" for a number as the file wrote it, kept short and printable.
std::string quoted(const std::string& word) { return "\"" + printable(word, 40) + "\""; }

class HeaderReader {
public:
    explicit HeaderReader(const std::string& path) : path_(path) {}

    [[noreturn]] void fail(const std::string& what) const {
        throw ToolBuildError(path_ + " line " + std::to_string(line_) + ": " + what);
    }

    // A finite number that a float holds (the whole word: "0.5", "-2", "1e-3").
    float number(const std::string& word, const char* what, const std::string& param) const {
        if (word.empty())
            fail("@param " + param + " has no " + what + " (write: @param NAME MIN MAX DEFAULT)");
        double value = 0.0;
        const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
        if (ec != std::errc() || end != word.data() + word.size())
            fail("@param " + param + ": the " + what + " " + quoted(word) + " is not a number");
        if (!std::isfinite(value) || std::abs(value) > 3.4e38)
            fail("@param " + param + ": the " + what + " " + quoted(word) + " is not a finite float");
        return static_cast<float>(value);
    }

    void param(const std::string& text, size_t at) {
        const std::string name = next_word(text, at);
        if (name.empty()) fail("@param has no name (write: @param NAME MIN MAX DEFAULT [description])");
        if (!valid_param_name(name))
            fail("@param " + quoted(name) +
                 ": a parameter's name is a-z, 0-9 and _, not starting with a digit");
        for (const ToolParam& p : header_.params)
            if (p.name == name) fail("@param " + name + " is declared twice");
        if (header_.params.size() == kMaxToolParams)
            fail("@param " + name + ": a tool has at most " + std::to_string(kMaxToolParams) +
                 " parameters (pv_stroke::params)");
        ToolParam p;
        p.name = name;
        p.min = number(next_word(text, at), "minimum", name);
        p.max = number(next_word(text, at), "maximum", name);
        p.default_value = number(next_word(text, at), "default", name);
        if (p.min > p.max)
            fail("@param " + name + ": the minimum " + format_number(p.min) + " is above the maximum " +
                 format_number(p.max));
        if (p.default_value < p.min || p.default_value > p.max)
            fail("@param " + name + ": the default " + format_number(p.default_value) + " is outside " +
                 format_number(p.min) + ".." + format_number(p.max));
        while (at < text.size() && is_space(text[at])) ++at;
        p.description = text.substr(at);
        header_.params.push_back(std::move(p));
    }

    void weight(const std::string& text, size_t at) {
        if (weight_seen_) fail("@weight is declared twice");
        weight_seen_ = true;
        const std::string mode = next_word(text, at);
        if (mode == "strength")
            header_.weight_mode = WeightMode::kStrength;
        else if (mode == "scales-tip")
            header_.weight_mode = WeightMode::kScalesTip;
        else
            fail("@weight must be \"strength\" or \"scales-tip\", not " + quoted(mode));
        if (!next_word(text, at).empty()) fail("@weight takes one word (strength or scales-tip)");
    }

    ToolHeader read(const std::string& source) {
        std::istringstream in(source);
        std::string line, text;
        while (std::getline(in, line)) {
            ++line_;
            if (is_blank(line)) continue;
            if (!comment_text(line, text)) break;  // the header ends at the first line of code
            if (text.empty() || text[0] != '@') continue;
            size_t at = 1;
            const std::string keyword = next_word(text, at);
            if (keyword == "param")
                param(text, at);
            else if (keyword == "weight")
                weight(text, at);
            else
                fail("unknown declaration @" + printable(keyword, 40) +
                     " (a tool's header knows @weight and @param)");
        }
        return header_;
    }

private:
    const std::string& path_;
    size_t line_ = 0;
    bool weight_seen_ = false;
    ToolHeader header_;
};

}  // namespace

ToolHeader parse_tool_header(const std::string& source, const std::string& path) {
    return HeaderReader(path).read(source);
}

void apply_param_defaults(const ToolInfo& tool, pv_stroke& stroke) {
    for (size_t k = 0; k < kMaxToolParams; ++k)
        stroke.params[k] = k < tool.params.size() ? tool.params[k].default_value : 0.0f;
}

int param_index(const ToolInfo& tool, const std::string& name) {
    for (size_t k = 0; k < tool.params.size(); ++k)
        if (tool.params[k].name == name) return static_cast<int>(k);
    return -1;
}

void set_param(const ToolInfo& tool, pv_stroke& stroke, const std::string& name, float value) {
    const int k = param_index(tool, name);
    if (k < 0) {
        std::string known;
        for (const ToolParam& p : tool.params) known += (known.empty() ? "" : ", ") + p.name;
        throw StrokeError("tool \"" + tool.name + "\" has no parameter \"" + printable(name, 40) + "\" (" +
                          (known.empty() ? "it has none" : "its parameters: " + known) + ")");
    }
    const ToolParam& p = tool.params[static_cast<size_t>(k)];
    if (!(value >= p.min && value <= p.max))
        throw StrokeError("tool \"" + tool.name + "\" parameter \"" + name + "\" must be " +
                          format_number(p.min) + ".." + format_number(p.max) + ", not " +
                          format_number(value));
    stroke.params[k] = value;
}

}  // namespace pv
