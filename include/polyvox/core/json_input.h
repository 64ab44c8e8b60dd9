// json_input.h — JSON files the artist hands PolyVox (stroke scripts, input timelines), read so
// that every error is one line naming the file and the place: a syntax error by line and column,
// a value by its JSON pointer (RFC 6901), with what was expected and what was found.
//   "strokes.json: /commands/3/stroke/brush/size: must be a number > 0 and <= 10, not 1e308"
// Numbers are checked before they are converted (a -1 never becomes 4294967295, a 1.5 never a
// 1), and printed as %g does (never 309 digits); names and keys are printed with control
// characters escaped, so a file cannot send the terminal escape codes.
#pragma once

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace pv {

// What the readers throw: "NAME: PLACE: what".
class JsonInputError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// The whole file as JSON: read_input_file's checks (a regular file, at most `max_bytes`; files.h)
// then parse_json. `what` names the input in messages ("the stroke script").
nlohmann::json read_json_file(const std::filesystem::path& path, std::string_view what, uint64_t max_bytes);

// A syntax error throws "NAME: not JSON at line L, column C: the parser's reason".
nlohmann::json parse_json(std::string_view text, const std::string& name);

// %g-like, without the exponent's '+' and leading zeros: 1e308, 0.005, 1e-9, inf, nan.
std::string format_number(double v);
// `text` for a message: at most `max_bytes` (then "..."), control characters as \xNN.
std::string printable(std::string_view text, size_t max_bytes = 80);
// `pointer` + "/" + `key`, the key escaped as RFC 6901 asks (~0, ~1).
std::string pointer_to(const std::string& pointer, std::string_view key);
std::string pointer_to(const std::string& pointer, size_t index);

// A closed or half-open interval for a number; the message states it.
struct NumberRange {
    double lo, hi;
    bool lo_open = false;  // lo itself is not allowed
};

// Checks the values of one document; every failure throws JsonInputError naming `name` and the
// value's pointer ("" is the whole document). Bounds are inclusive unless a NumberRange says otherwise.
class JsonChecker {
public:
    explicit JsonChecker(std::string name) : name_(std::move(name)) {}
    const std::string& name() const { return name_; }

    [[noreturn]] void fail(const std::string& pointer, const std::string& what) const;

    // `j` is an object and every key is one of `allowed` (else "unknown field "x" (a, b, c)").
    void object(const nlohmann::json& j, const std::string& pointer,
                std::initializer_list<std::string_view> allowed) const;
    // The member `key` of an object, or nullptr.
    static const nlohmann::json* find(const nlohmann::json& object, std::string_view key);
    const nlohmann::json& required(const nlohmann::json& object, const std::string& pointer,
                                   std::string_view key) const;
    // An array of `min_size` to `max_size` elements.
    void array(const nlohmann::json& j, const std::string& pointer, size_t min_size, size_t max_size) const;

    double number(const nlohmann::json& j, const std::string& pointer, NumberRange range) const;
    // An integer (a number with no fraction; 7.0 counts) in [lo, hi].
    int64_t integer(const nlohmann::json& j, const std::string& pointer, int64_t lo, int64_t hi) const;
    bool boolean(const nlohmann::json& j, const std::string& pointer) const;
    // A string of at most `max_bytes`; with `no_controls`, control characters (C0, DEL, C1) are refused.
    std::string string(const nlohmann::json& j, const std::string& pointer, size_t max_bytes,
                       bool no_controls = true) const;

    // [x, y, ...]: N numbers, each in `range`.
    template <int N>
    glm::vec<N, float> vec(const nlohmann::json& j, const std::string& pointer, NumberRange range) const {
        array(j, pointer, N, N);
        glm::vec<N, float> v;
        for (int i = 0; i < N; ++i)
            v[i] = static_cast<float>(number(j[size_t(i)], pointer_to(pointer, size_t(i)), range));
        return v;
    }

private:
    std::string name_;
};

// The JSON type of `j` for messages: "a number", "a string", "an object", ...
std::string json_kind(const nlohmann::json& j);
// A scalar as the file wrote it (5, 1e308, "text", true), else its kind: for "..., not X".
std::string value_text(const nlohmann::json& j);

}  // namespace pv
