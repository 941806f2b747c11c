#include "fahv/recording/cdr_decoder.hpp"

#include <cctype>
#include <charconv>
#include <cstring>

namespace fahv::recording {
namespace {

std::string_view trim(std::string_view s) {
  return trim_whitespace(s);
}

// "[unit] text" -> unit; otherwise empty.
std::string leading_unit(std::string_view comment) {
  if (!comment.starts_with('[')) return {};
  const auto close = comment.find(']');
  return close == std::string_view::npos ? std::string()
                                         : std::string(trim(comment.substr(1, close - 1)));
}

// "h [ft], V [ft/s], ..." with exactly n items -> (name, unit) pairs; else empty.
std::vector<Column> element_names(std::string_view comment, std::size_t n) {
  std::vector<Column> out;
  if (comment.starts_with('[')) return out;
  while (!comment.empty()) {
    const auto comma = comment.find(',');
    std::string_view item = trim(comment.substr(0, comma));
    comment = comma == std::string_view::npos ? std::string_view() : comment.substr(comma + 1);
    const auto open = item.find('[');
    const auto close = item.rfind(']');
    if (open == std::string_view::npos || close != item.size() - 1 || open == 0) return {};
    const std::string_view name = trim(item.substr(0, open));
    if (name.empty() || name.find_first_of(" \t") != std::string_view::npos) return {};
    out.push_back({std::string(name), std::string(trim(item.substr(open + 1, close - open - 1)))});
  }
  if (out.size() != n) out.clear();
  return out;
}

bool is_text_bytes(const FieldDef& f) {
  return (f.primitive == Primitive::uint8 || f.primitive == Primitive::char_) &&
         f.array != ArrayKind::none && f.comment.find("ASCII") != std::string::npos;
}

class Cursor {
 public:
  explicit Cursor(std::span<const std::byte> body) : b_(body) {}
  void align(std::size_t a) {
    const std::size_t pad = (a - pos_ % a) % a;
    need(pad, "alignment padding");
    pos_ += pad;
  }
  template <typename T>
  T get(const std::string& field) {
    align(sizeof(T));
    need(sizeof(T), field);
    T v{};
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string_view bytes(std::size_t n, const std::string& field) {
    need(n, field);
    std::string_view s(reinterpret_cast<const char*>(b_.data() + pos_), n);
    pos_ += n;
    return s;
  }
  void need(std::size_t n, const std::string& field) const {
    if (n > b_.size() - pos_)
      throw CdrError("The message ends inside field '" + field + "' (needs " + std::to_string(n) +
                     " bytes at offset " + std::to_string(pos_ + 4) + ", " +
                     std::to_string(b_.size() - pos_) + " left).");
  }

 private:
  std::span<const std::byte> b_;
  std::size_t pos_ = 0;
};

FieldValue read_primitive(Cursor& c, Primitive p, const std::string& field) {
  switch (p) {
    case Primitive::bool_:
    case Primitive::byte_:
    case Primitive::char_:
    case Primitive::uint8:
      return std::uint64_t{c.get<std::uint8_t>(field)};
    case Primitive::int8:
      return std::int64_t{c.get<std::int8_t>(field)};
    case Primitive::int16:
      return std::int64_t{c.get<std::int16_t>(field)};
    case Primitive::uint16:
      return std::uint64_t{c.get<std::uint16_t>(field)};
    case Primitive::int32:
      return std::int64_t{c.get<std::int32_t>(field)};
    case Primitive::uint32:
      return std::uint64_t{c.get<std::uint32_t>(field)};
    case Primitive::int64:
      return c.get<std::int64_t>(field);
    case Primitive::uint64:
      return c.get<std::uint64_t>(field);
    case Primitive::float32:
      return c.get<float>(field);
    case Primitive::float64:
      return c.get<double>(field);
    case Primitive::string: {
      const auto n = c.get<std::uint32_t>(field);
      std::string_view s = c.bytes(n, field);
      if (!s.empty() && s.back() == '\0') s.remove_suffix(1);
      return std::string(s);
    }
    case Primitive::none:
      break;
  }
  throw CdrError("Field '" + field + "' has no primitive type.");
}

struct Decoder {
  const MsgDefinitions& defs;
  Cursor& c;
  std::vector<FieldValue>& out;

  void element(const FieldDef& f, const std::string& path, std::vector<FieldValue>& sink) {
    if (f.primitive != Primitive::none) {
      sink.push_back(read_primitive(c, f.primitive, path));
    } else {
      Decoder sub{defs, c, sink};
      sub.message(defs.get(f.complex), path + ".");
    }
  }

  void message(const MsgDef& def, const std::string& prefix) {
    for (const auto& f : def.fields) {
      const std::string path = prefix + f.name;
      if (f.array == ArrayKind::none) {
        element(f, path, out);
        continue;
      }
      std::size_t n = f.array_size;
      if (f.array != ArrayKind::fixed) {
        n = c.get<std::uint32_t>(path + " (sequence length)");
        if (f.array == ArrayKind::bounded && n > f.array_size)
          throw CdrError("Field '" + path + "' has " + std::to_string(n) +
                         " elements, more than its bound " + std::to_string(f.array_size) + ".");
      }
      if (is_text_bytes(f)) {
        std::string_view s = c.bytes(n, path);
        while (!s.empty() && s.back() == '\0') s.remove_suffix(1);
        out.emplace_back(std::string(s));
      } else if (f.array == ArrayKind::fixed) {
        for (std::size_t i = 0; i < n; ++i) element(f, path, out);
      } else {
        std::vector<FieldValue> items;
        if (f.primitive != Primitive::none && primitive_size(f.primitive) > 0)
          c.need(n * primitive_size(f.primitive), path);
        for (std::size_t i = 0; i < n; ++i) element(f, path, items);
        std::string joined;
        for (std::size_t i = 0; i < items.size(); ++i) {
          if (i > 0) joined += ' ';
          joined += format_value(items[i]);
        }
        out.emplace_back(std::move(joined));
      }
    }
  }
};

template <typename T>
std::string to_text(T v) {
  char buf[64];
  const auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, p) : std::string("?");
}

}  // namespace

std::string format_value(const FieldValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::string>)
          return x;
        else
          return to_text(x);
      },
      v);
}

CdrFlattener::CdrFlattener(MsgDefinitions defs) : defs_(std::move(defs)) {
  build_columns(defs_.get(defs_.root), "");
}

void CdrFlattener::build_columns(const MsgDef& def, const std::string& prefix) {
  for (const auto& f : def.fields) {
    const std::string path = prefix + f.name;
    const std::string unit = leading_unit(f.comment);
    if (f.array == ArrayKind::none) {
      if (f.primitive != Primitive::none)
        columns_.push_back({path, unit});
      else
        build_columns(defs_.get(f.complex), path + ".");
    } else if (f.array == ArrayKind::fixed && !is_text_bytes(f)) {
      const auto names = element_names(f.comment, f.array_size);
      for (std::size_t i = 0; i < f.array_size; ++i) {
        const std::string ep = path + "." + (names.empty() ? std::to_string(i) : names[i].name);
        const std::string eu = names.empty() ? unit : names[i].unit;
        if (f.primitive != Primitive::none)
          columns_.push_back({ep, eu});
        else
          build_columns(defs_.get(f.complex), ep + ".");
      }
    } else {
      columns_.push_back({path, unit});  // text bytes or a sequence: one text column
    }
  }
}

void CdrFlattener::decode(std::span<const std::byte> cdr, std::vector<FieldValue>& out) const {
  out.clear();
  if (cdr.size() < 4)
    throw CdrError("The message has " + std::to_string(cdr.size()) +
                   " bytes, fewer than the 4-byte CDR encapsulation header.");
  const auto kind = static_cast<unsigned>(cdr[1]);
  if (cdr[0] != std::byte{0} || kind != 0x01) {
    throw CdrError("Unsupported CDR encapsulation " +
                   std::to_string(static_cast<unsigned>(cdr[0])) + " " + std::to_string(kind) +
                   ": only XCDR1 little-endian (00 01) is decoded.");
  }
  Cursor c(cdr.subspan(4));
  Decoder d{defs_, c, out};
  d.message(defs_.get(defs_.root), "");
  if (out.size() != columns_.size())
    throw CdrError("Decoded " + std::to_string(out.size()) + " values for " +
                   std::to_string(columns_.size()) + " columns.");
}

}  // namespace fahv::recording
