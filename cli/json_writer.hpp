#pragma once
// A small JSON writer: values appended in order, commas placed by the writer. Numbers are
// printed in the shortest form that reads back to the same double; strings are escaped
// (quotes, backslashes, control characters), other bytes pass through as they are.

#include "render/geometry.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace hillray::cli {

class JsonWriter {
 public:
  std::string take() { return std::move(out_); }

  void beginObject() { open('{'); }
  void endObject() { close('}'); }
  void beginArray() { open('['); }
  void endArray() { close(']'); }

  void key(std::string_view name) {
    separate();
    string(name);
    out_ += ": ";
    afterKey_ = true;
  }

  template <typename Value>
  void field(std::string_view name, const Value& v) {
    key(name);
    value(v);
  }

  void value(double number) {
    separate();
    if (!std::isfinite(number)) {  // JSON has no infinities
      out_ += "null";
      return;
    }
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, number);
    out_.append(text, result.ptr);
  }
  void value(int number) { value(static_cast<double>(number)); }
  void value(unsigned number) { value(static_cast<double>(number)); }
  void value(bool flag) {
    separate();
    out_ += flag ? "true" : "false";
  }
  void value(const char* text) { value(std::string_view(text)); }
  void value(const std::string& text) { value(std::string_view(text)); }
  void value(std::string_view text) {
    separate();
    string(text);
  }
  void value(const Vec3& v) {
    beginArray();
    for (int i = 0; i < 3; ++i) value(v[i]);
    endArray();
  }
  void null() {
    separate();
    out_ += "null";
  }

 private:
  void open(char bracket) {
    separate();
    out_ += bracket;
    first_.push_back(true);
  }
  void close(char bracket) {
    first_.pop_back();
    out_ += bracket;
  }
  void separate() {
    if (afterKey_) {
      afterKey_ = false;
      return;
    }
    if (!first_.empty()) {
      if (!first_.back()) out_ += ", ";
      first_.back() = false;
    }
  }
  void string(std::string_view text) {
    out_ += '"';
    for (const char c : text) {
      const auto byte = static_cast<unsigned char>(c);
      if (c == '"' || c == '\\') {
        out_ += '\\';
        out_ += c;
      } else if (byte < 0x20 || byte == 0x7f) {
        char escaped[8];
        std::snprintf(escaped, sizeof escaped, "\\u%04x", byte);
        out_ += escaped;
      } else {
        out_ += c;  // bytes >= 0x80 pass through: names come from UTF-8 or Latin-1 files
      }
    }
    out_ += '"';
  }

  std::string out_;
  std::vector<bool> first_;
  bool afterKey_ = false;
};

}  // namespace hillray::cli
