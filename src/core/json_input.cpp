// json_input.cpp — see json_input.h.
#include "polyvox/core/json_input.h"

#include <cmath>
#include <cstdio>

#include "polyvox/core/files.h"

namespace pv {
namespace {

using nlohmann::json;

std::string range_text(NumberRange r) {
    return std::string(r.lo_open ? "> " : ">= ") + format_number(r.lo) + " and <= " + format_number(r.hi);
}

}  // namespace

std::string value_text(const json& j) {
    if (j.is_number_unsigned()) return std::to_string(j.get<uint64_t>());
    if (j.is_number_integer()) return std::to_string(j.get<int64_t>());
    if (j.is_number_float()) return format_number(j.get<double>());
    if (j.is_string()) return "\"" + printable(j.get_ref<const std::string&>(), 40) + "\"";
    if (j.is_boolean()) return j.get<bool>() ? "true" : "false";
    return json_kind(j);
}

json read_json_file(const std::filesystem::path& path, std::string_view what, uint64_t max_bytes) {
    return parse_json(read_input_file(path, what, max_bytes), path.string());
}

namespace {

[[noreturn]] void syntax_error(std::string_view text, const std::string& name, size_t offset,
                               const std::string& reason) {
    size_t line = 1, column = 1;
    for (size_t i = 0; i < std::min(offset, text.size()); ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    throw JsonInputError(name + ": not JSON at line " + std::to_string(line) + ", column " +
                         std::to_string(column) + ": " + printable(reason, 200));
}

}  // namespace

json parse_json(std::string_view text, const std::string& name) {
    try {
        return json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        // The reason without nlohmann's "[json.exception.parse_error.101] parse error at ...: ";
        // its byte is one past the character it stopped at (1-based).
        std::string reason = e.what();
        const size_t at = reason.find("parse error");
        const size_t colon = at == std::string::npos ? std::string::npos : reason.find(": ", at);
        reason = colon == std::string::npos ? "syntax error" : reason.substr(colon + 2);
        syntax_error(text, name, e.byte > 0 ? e.byte - 1 : 0, reason);
    } catch (const json::out_of_range& e) {
        // "number overflow parsing '1e400'" (a number beyond a double) names the number, not its
        // place: the place is where that number first appears.
        const std::string what = e.what();
        const size_t open = what.find('\'');
        const size_t close = open == std::string::npos ? std::string::npos : what.find('\'', open + 1);
        const std::string number =
            close == std::string::npos ? std::string() : what.substr(open + 1, close - open - 1);
        const size_t offset = number.empty() ? std::string_view::npos : text.find(number);
        syntax_error(text, name, offset == std::string_view::npos ? 0 : offset,
                     number.empty() ? "a number is beyond the range of a double"
                                    : "the number " + number + " is beyond the range of a double");
    }
}

std::string format_number(double v) {
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    std::string s = buffer;
    // 1e+308 -> 1e308, 1e-05 -> 1e-5.
    const size_t e = s.find('e');
    if (e != std::string::npos) {
        std::string mantissa = s.substr(0, e), exponent = s.substr(e + 1);
        std::string sign;
        if (!exponent.empty() && (exponent[0] == '+' || exponent[0] == '-')) {
            if (exponent[0] == '-') sign = "-";
            exponent.erase(0, 1);
        }
        while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
        s = mantissa + "e" + sign + exponent;
    }
    return s;
}

std::string printable(std::string_view text, size_t max_bytes) {
    std::string out;
    const size_t n = std::min(text.size(), max_bytes);
    for (size_t i = 0; i < n; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        // C1 controls (U+0080..U+009F: 0xC2 0x80..0x9F in UTF-8) include the terminal's CSI.
        const bool c1 = c == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) >= 0x80 &&
                        static_cast<unsigned char>(text[i + 1]) <= 0x9F;
        if (c < 0x20 || c == 0x7F || c1) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02X", c1 ? static_cast<unsigned char>(text[++i]) : c);
            out += hex;
        } else {
            out += static_cast<char>(c);
        }
    }
    if (text.size() > max_bytes) out += "...";
    return out;
}

std::string pointer_to(const std::string& pointer, std::string_view key) {
    std::string out = pointer + "/";
    for (const char c : key) {
        if (c == '~')
            out += "~0";
        else if (c == '/')
            out += "~1";
        else
            out += c;
    }
    return out;
}

std::string pointer_to(const std::string& pointer, size_t index) {
    return pointer + "/" + std::to_string(index);
}

std::string json_kind(const json& j) {
    switch (j.type()) {
        case json::value_t::null:
            return "null";
        case json::value_t::object:
            return "an object";
        case json::value_t::array:
            return "an array";
        case json::value_t::string:
            return "a string";
        case json::value_t::boolean:
            return "a boolean";
        case json::value_t::number_integer:
        case json::value_t::number_unsigned:
        case json::value_t::number_float:
            return "a number";
        default:
            return "something else";
    }
}

void JsonChecker::fail(const std::string& pointer, const std::string& what) const {
    // An empty pointer is the whole document: the file's name is the place.
    throw JsonInputError(name_ + ": " + (pointer.empty() ? std::string() : printable(pointer, 200) + ": ") +
                         what);
}

void JsonChecker::object(const json& j, const std::string& pointer,
                         std::initializer_list<std::string_view> allowed) const {
    if (!j.is_object()) fail(pointer, "must be an object, not " + json_kind(j));
    for (const auto& item : j.items()) {
        bool known = false;
        for (const std::string_view a : allowed) known = known || item.key() == a;
        if (known) continue;
        std::string list;
        for (const std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(pointer_to(pointer, item.key()), "unknown field \"" + printable(item.key(), 40) + "\" (" +
                                                  (list.empty() ? "none allowed" : "allowed: " + list) + ")");
    }
}

const json* JsonChecker::find(const json& object, std::string_view key) {
    if (!object.is_object()) return nullptr;
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
}

const json& JsonChecker::required(const json& object, const std::string& pointer,
                                  std::string_view key) const {
    const json* j = find(object, key);
    if (!j) fail(pointer, "missing \"" + std::string(key) + "\"");
    return *j;
}

void JsonChecker::array(const json& j, const std::string& pointer, size_t min_size, size_t max_size) const {
    if (!j.is_array()) {
        fail(pointer, min_size == max_size ? "must be an array of " + std::to_string(min_size) +
                                                 " numbers, not " + json_kind(j)
                                           : "must be an array, not " + json_kind(j));
    }
    if (j.size() < min_size || j.size() > max_size) {
        if (min_size == max_size)
            fail(pointer,
                 "must hold " + std::to_string(min_size) + " elements, not " + std::to_string(j.size()));
        fail(pointer, "must hold " + std::to_string(min_size) + " to " + std::to_string(max_size) +
                          " elements, not " + std::to_string(j.size()));
    }
}

double JsonChecker::number(const json& j, const std::string& pointer, NumberRange r) const {
    if (!j.is_number()) fail(pointer, "must be a number " + range_text(r) + ", not " + value_text(j));
    const double v = j.get<double>();
    if (!std::isfinite(v) || (r.lo_open ? !(v > r.lo) : !(v >= r.lo)) || !(v <= r.hi))
        fail(pointer, "must be a number " + range_text(r) + ", not " + value_text(j));
    return v;
}

int64_t JsonChecker::integer(const json& j, const std::string& pointer, int64_t lo, int64_t hi) const {
    const std::string expected =
        "must be an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", not ";
    if (j.is_number_unsigned()) {
        const uint64_t v = j.get<uint64_t>();
        if (hi < 0 || v > static_cast<uint64_t>(hi) || static_cast<int64_t>(v) < lo)
            fail(pointer, expected + value_text(j));
        return static_cast<int64_t>(v);
    }
    if (j.is_number_integer()) {
        const int64_t v = j.get<int64_t>();
        if (v < lo || v > hi) fail(pointer, expected + value_text(j));
        return v;
    }
    if (j.is_number_float()) {
        const double v = j.get<double>();
        // Compared as doubles first, so that no out-of-range value is ever converted.
        if (!std::isfinite(v) || v != std::floor(v) || v < static_cast<double>(lo) ||
            v > static_cast<double>(hi))
            fail(pointer, expected + value_text(j));
        return static_cast<int64_t>(v);
    }
    fail(pointer, expected + value_text(j));
}

bool JsonChecker::boolean(const json& j, const std::string& pointer) const {
    if (!j.is_boolean()) fail(pointer, "must be true or false, not " + value_text(j));
    return j.get<bool>();
}

std::string JsonChecker::string(const json& j, const std::string& pointer, size_t max_bytes,
                                bool no_controls) const {
    if (!j.is_string()) fail(pointer, "must be a string, not " + value_text(j));
    const std::string& s = j.get_ref<const std::string&>();
    if (s.size() > max_bytes)
        fail(pointer,
             "must be at most " + std::to_string(max_bytes) + " bytes long, not " + std::to_string(s.size()));
    if (no_controls && printable(s, s.size()) != s)
        fail(pointer, "must not hold control characters (\"" + printable(s, 40) + "\")");
    return s;
}

}  // namespace pv
