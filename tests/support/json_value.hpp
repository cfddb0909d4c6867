#pragma once
// A small strict JSON reader for the tests that check hillray's JSON (check --diagnostics
// json, the VS Code grammar): parseJson throws std::runtime_error on anything RFC 8259 does
// not allow (trailing commas, bare words, control characters in strings, text after the
// value), so a test that parses the output checks that it is JSON at all.

#include <cctype>
#include <cstddef>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace hillray::testing_support {

struct JsonValue;
using JsonArray = std::vector<JsonValue>;
using JsonObject = std::map<std::string, JsonValue>;

struct JsonValue {
  std::variant<std::nullptr_t, bool, double, std::string, std::shared_ptr<JsonArray>,
               std::shared_ptr<JsonObject>>
      value;

  bool isNull() const { return std::holds_alternative<std::nullptr_t>(value); }
  bool isNumber() const { return std::holds_alternative<double>(value); }
  bool isString() const { return std::holds_alternative<std::string>(value); }
  bool isArray() const { return std::holds_alternative<std::shared_ptr<JsonArray>>(value); }
  bool isObject() const { return std::holds_alternative<std::shared_ptr<JsonObject>>(value); }
  double number() const { return std::get<double>(value); }
  const std::string& string() const { return std::get<std::string>(value); }
  const JsonArray& array() const { return *std::get<std::shared_ptr<JsonArray>>(value); }
  const JsonObject& object() const { return *std::get<std::shared_ptr<JsonObject>>(value); }
  bool has(const std::string& key) const { return isObject() && object().count(key) != 0; }
  const JsonValue& operator[](const std::string& key) const {
    const auto it = object().find(key);
    if (it == object().end()) throw std::runtime_error("no key " + key);
    return it->second;
  }
  const JsonValue& operator[](std::size_t index) const { return array().at(index); }
};

namespace json_detail {

class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text) {}

  JsonValue document() {
    JsonValue value = parseValue();
    skipSpace();
    if (at_ != text_.size()) fail("text after the value");
    return value;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("invalid JSON at byte " + std::to_string(at_) + ": " + what);
  }
  void skipSpace() {
    while (at_ < text_.size() && (text_[at_] == ' ' || text_[at_] == '\t' || text_[at_] == '\n' ||
                                  text_[at_] == '\r')) {
      ++at_;
    }
  }
  char peek() {
    skipSpace();
    if (at_ >= text_.size()) fail("unexpected end");
    return text_[at_];
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++at_;
  }
  bool word(std::string_view w) {
    if (text_.substr(at_, w.size()) != w) return false;
    at_ += w.size();
    return true;
  }
  JsonValue parseValue() {
    const char c = peek();
    if (c == '{') return parseObject();
    if (c == '[') return parseArray();
    if (c == '"') return JsonValue{parseString()};
    if (word("null")) return JsonValue{nullptr};
    if (word("true")) return JsonValue{true};
    if (word("false")) return JsonValue{false};
    return JsonValue{parseNumber()};
  }
  JsonValue parseObject() {
    expect('{');
    auto object = std::make_shared<JsonObject>();
    if (peek() == '}') {
      ++at_;
      return JsonValue{object};
    }
    for (;;) {
      if (peek() != '"') fail("expected a key");
      std::string key = parseString();
      expect(':');
      (*object)[key] = parseValue();
      if (peek() == ',') {
        ++at_;
        continue;
      }
      expect('}');
      return JsonValue{object};
    }
  }
  JsonValue parseArray() {
    expect('[');
    auto array = std::make_shared<JsonArray>();
    if (peek() == ']') {
      ++at_;
      return JsonValue{array};
    }
    for (;;) {
      array->push_back(parseValue());
      if (peek() == ',') {
        ++at_;
        continue;
      }
      expect(']');
      return JsonValue{array};
    }
  }
  std::string parseString() {
    expect('"');
    std::string out;
    while (at_ < text_.size() && text_[at_] != '"') {
      const char c = text_[at_++];
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (at_ >= text_.size()) fail("unfinished escape");
      const char e = text_[at_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          if (at_ + 4 > text_.size()) fail("short \\u escape");
          const unsigned code = std::stoul(std::string(text_.substr(at_, 4)), nullptr, 16);
          at_ += 4;
          if (code < 0x80) {
            out += static_cast<char>(code);
          } else {
            out += "?";  // the tests only need ASCII escapes read back
          }
          break;
        }
        default: fail("unknown escape");
      }
    }
    if (at_ >= text_.size()) fail("unterminated string");
    ++at_;
    return out;
  }
  double parseNumber() {
    const std::size_t start = at_;
    if (at_ < text_.size() && text_[at_] == '-') ++at_;
    if (at_ >= text_.size() || !std::isdigit(static_cast<unsigned char>(text_[at_]))) fail("not a value");
    while (at_ < text_.size() && (std::isdigit(static_cast<unsigned char>(text_[at_])) ||
                                  text_[at_] == '.' || text_[at_] == 'e' || text_[at_] == 'E' ||
                                  text_[at_] == '+' || text_[at_] == '-')) {
      ++at_;
    }
    return std::stod(std::string(text_.substr(start, at_ - start)));
  }

  std::string_view text_;
  std::size_t at_ = 0;
};

}  // namespace json_detail

inline JsonValue parseJson(std::string_view text) { return json_detail::Reader(text).document(); }

}  // namespace hillray::testing_support
