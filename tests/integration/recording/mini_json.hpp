#pragma once
// A minimal JSON reader for the tests (objects, arrays, strings without
// \u escapes beyond ASCII, numbers kept as their text, true/false/null).
#include <cstddef>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace fahv::recording::testing {

struct Json {
  enum class Kind { null, boolean, number, string, array, object } kind = Kind::null;
  std::string text;  // number text, string value, or "true"/"false"
  std::vector<Json> items;
  std::map<std::string, Json> fields;

  const Json& operator[](const std::string& k) const {
    const auto it = fields.find(k);
    if (it == fields.end()) throw std::out_of_range("JSON has no key '" + k + "'");
    return it->second;
  }
  bool has(const std::string& k) const { return fields.count(k) != 0; }
  double number() const { return std::stod(text); }

  // Flattens to "a.b.0" -> leaf.
  void flatten(const std::string& prefix, std::map<std::string, const Json*>& out) const {
    if (kind == Kind::object) {
      for (const auto& [k, v] : fields) v.flatten(prefix.empty() ? k : prefix + "." + k, out);
    } else if (kind == Kind::array) {
      for (std::size_t i = 0; i < items.size(); ++i)
        items[i].flatten(prefix + "." + std::to_string(i), out);
    } else {
      out[prefix] = this;
    }
  }
};

class JsonParser {
 public:
  explicit JsonParser(const std::string& s) : s_(s) {}
  Json parse() {
    Json v = value();
    ws();
    if (p_ != s_.size()) fail("trailing characters");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON: " + what + " at offset " + std::to_string(p_));
  }
  void ws() {
    while (p_ < s_.size() && (s_[p_] == ' ' || s_[p_] == '\n' || s_[p_] == '\r' || s_[p_] == '\t'))
      ++p_;
  }
  char peek() {
    ws();
    if (p_ >= s_.size()) fail("unexpected end");
    return s_[p_];
  }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++p_;
  }
  std::string str() {
    expect('"');
    std::string out;
    while (p_ < s_.size() && s_[p_] != '"') {
      char c = s_[p_++];
      if (c == '\\') {
        const char e = s_.at(p_++);
        switch (e) {
          case 'n':
            out += '\n';
            break;
          case 't':
            out += '\t';
            break;
          case 'r':
            out += '\r';
            break;
          case 'b':
            out += '\b';
            break;
          case 'f':
            out += '\f';
            break;
          case 'u':
            out += static_cast<char>(std::stoi(s_.substr(p_, 4), nullptr, 16));
            p_ += 4;
            break;
          default:
            out += e;
            break;
        }
      } else {
        out += c;
      }
    }
    expect('"');
    return out;
  }
  Json value() {
    Json v;
    const char c = peek();
    if (c == '{') {
      v.kind = Json::Kind::object;
      ++p_;
      if (peek() == '}') {
        ++p_;
        return v;
      }
      for (;;) {
        std::string k = str();
        expect(':');
        v.fields[k] = value();
        if (peek() == ',') {
          ++p_;
          continue;
        }
        expect('}');
        return v;
      }
    }
    if (c == '[') {
      v.kind = Json::Kind::array;
      ++p_;
      if (peek() == ']') {
        ++p_;
        return v;
      }
      for (;;) {
        v.items.push_back(value());
        if (peek() == ',') {
          ++p_;
          continue;
        }
        expect(']');
        return v;
      }
    }
    if (c == '"') {
      v.kind = Json::Kind::string;
      v.text = str();
      return v;
    }
    const std::size_t start = p_;
    while (p_ < s_.size() && std::string_view(",]} \n\r\t").find(s_[p_]) == std::string_view::npos)
      ++p_;
    v.text = s_.substr(start, p_ - start);
    if (v.text == "null")
      v.kind = Json::Kind::null;
    else if (v.text == "true" || v.text == "false")
      v.kind = Json::Kind::boolean;
    else if (v.text.empty())
      fail("unexpected character");
    else
      v.kind = Json::Kind::number;
    return v;
  }
  const std::string& s_;
  std::size_t p_ = 0;
};

}  // namespace fahv::recording::testing
