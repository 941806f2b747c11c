// Every idl/**/*.msg has an .idl beside it that declares the same fields:
// names, types, array sizes, order; and the IDL modules are <package>::msg.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Field {
  std::string type;  // IDL spelling: double, uint8, builtin_interfaces::msg::Time
  std::string name;
  int array = 0;  // 0: scalar
  bool operator==(const Field&) const = default;
};

std::ostream& operator<<(std::ostream& o, const Field& f) {
  return o << f.type << " " << f.name << (f.array ? "[" + std::to_string(f.array) + "]" : "");
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error("cannot open " + p.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// .msg type -> IDL type, as rosidl maps them.
std::string idl_type(const std::string& msg_type, const std::string& package) {
  static const std::map<std::string, std::string> primitives{
      {"bool", "boolean"},   {"byte", "octet"},  {"char", "uint8"},    {"float32", "float"},
      {"float64", "double"}, {"int8", "int8"},   {"uint8", "uint8"},   {"int16", "int16"},
      {"uint16", "uint16"},  {"int32", "int32"}, {"uint32", "uint32"}, {"int64", "int64"},
      {"uint64", "uint64"}};
  if (auto it = primitives.find(msg_type); it != primitives.end()) return it->second;
  const auto slash = msg_type.find('/');
  if (slash == std::string::npos) return package + "::msg::" + msg_type;
  return msg_type.substr(0, slash) + "::msg::" + msg_type.substr(slash + 1);
}

std::vector<Field> parse_msg(const fs::path& p, const std::string& package) {
  std::vector<Field> fields;
  std::istringstream in(read(p));
  std::string line;
  const std::regex re(R"(^\s*([A-Za-z0-9_/]+)(\[(\d+)\])?\s+([A-Za-z_][A-Za-z0-9_]*)\s*$)");
  while (std::getline(in, line)) {
    if (auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::smatch m;
    if (!std::regex_match(line, m, re))
      throw std::runtime_error(p.string() + ": cannot parse line \"" + line + "\"");
    fields.push_back({idl_type(m[1], package), m[4], m[3].matched ? std::stoi(m[3]) : 0});
  }
  return fields;
}

struct Idl {
  std::vector<std::string> modules;
  std::string struct_name;
  std::vector<Field> fields;
};

Idl parse_idl(const fs::path& p) {
  std::string text;
  {
    std::istringstream in(read(p));
    std::string line;
    while (std::getline(in, line)) {
      if (auto c = line.find("//"); c != std::string::npos) line.erase(c);
      if (line.find('#') != std::string::npos) continue;  // preprocessor
      text += line + "\n";
    }
  }
  Idl idl;
  const std::regex module_re(R"(module\s+([A-Za-z_][A-Za-z0-9_]*)\s*\{)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), module_re);
       it != std::sregex_iterator(); ++it) {
    idl.modules.push_back((*it)[1]);
  }
  std::smatch m;
  if (!std::regex_search(text, m,
                         std::regex(R"(struct\s+([A-Za-z_][A-Za-z0-9_]*)\s*\{([^}]*)\})"))) {
    throw std::runtime_error(p.string() + ": no struct found");
  }
  idl.struct_name = m[1];
  std::string body = m[2];
  std::istringstream members(body);
  std::string decl;
  const std::regex decl_re(
      R"(^\s*([A-Za-z_][A-Za-z0-9_:]*)\s+([A-Za-z_][A-Za-z0-9_]*)\s*(\[\s*(\d+)\s*\])?\s*$)");
  while (std::getline(members, decl, ';')) {
    if (decl.find_first_not_of(" \t\r\n") == std::string::npos) continue;
    std::smatch d;
    if (!std::regex_match(decl, d, decl_re))
      throw std::runtime_error(p.string() + ": cannot parse member \"" + decl + "\"");
    idl.fields.push_back({d[1], d[2], d[4].matched ? std::stoi(d[4]) : 0});
  }
  return idl;
}

std::vector<fs::path> msg_files() {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(FAHV_SOURCE_DIR) / "idl")) {
    if (e.is_regular_file() && e.path().extension() == ".msg") out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(MsgIdlConsistency, EveryMsgHasAnIdlWithTheSameFields) {
  const auto files = msg_files();
  ASSERT_GE(files.size(), 5u)
      << "expected at least Time, Clock, PlantState, Reference, Control under idl/";
  for (const fs::path& msg : files) {
    SCOPED_TRACE(msg.string());
    const std::string package = msg.parent_path().parent_path().filename().string();
    ASSERT_EQ(msg.parent_path().filename(), "msg");
    fs::path idl_path = msg;
    idl_path.replace_extension(".idl");
    ASSERT_TRUE(fs::exists(idl_path))
        << idl_path << " is missing: every .msg needs its .idl beside it.";
    const auto msg_fields = parse_msg(msg, package);
    const Idl idl = parse_idl(idl_path);
    EXPECT_EQ(idl.modules, (std::vector<std::string>{package, "msg"}))
        << "IDL layout must be module " << package << " { module msg { struct ... }; };";
    EXPECT_EQ(idl.struct_name, msg.stem().string());
    ASSERT_EQ(idl.fields.size(), msg_fields.size()) << "field count differs";
    for (std::size_t i = 0; i < msg_fields.size(); ++i) {
      EXPECT_EQ(idl.fields[i], msg_fields[i]) << "field " << i << " differs between .msg and .idl";
    }
  }
}

TEST(MsgIdlConsistency, TheParserSeesADrift) {
  // A guard on the test itself: a renamed field or a changed size must not compare equal.
  EXPECT_FALSE((Field{"double", "x", 9} == Field{"double", "x", 8}));
  EXPECT_FALSE((Field{"double", "x", 9} == Field{"double", "y", 9}));
  EXPECT_FALSE((Field{"double", "x", 9} == Field{"float", "x", 9}));
  EXPECT_EQ(idl_type("builtin_interfaces/Time", "fahv_msgs"), "builtin_interfaces::msg::Time");
  EXPECT_EQ(idl_type("float64", "fahv_msgs"), "double");
}
