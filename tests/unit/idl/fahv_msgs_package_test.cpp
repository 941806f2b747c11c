// idl/fahv_msgs is a ROS 2 interface package that colcon can build: its
// package.xml is a format 3 manifest with the dependencies rosidl needs, its
// CMakeLists.txt generates exactly the msg/*.msg files with the packages those
// files use, and fahvsim's own build never enters the folder. No ROS 2 here,
// so the checks read the files: package.xml with a small strict XML reader,
// the CMake files as CMake command arguments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <regex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "fahv/recording/msg_definition.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path kPackageDir = fs::path(FAHV_IDL_SOURCE_DIR) / "fahv_msgs";

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + p.string());
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// --- A small XML reader: elements, attributes, text, comments, processing
// instructions and the five predefined entities; anything else (CDATA, a DTD,
// other entities, a mismatched or unclosed tag) is an error naming the line.
struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::vector<std::unique_ptr<Element>> children;
  std::string text;  // character data directly inside, entities decoded

  std::vector<const Element*> all(const std::string& child) const {
    std::vector<const Element*> out;
    for (const auto& c : children)
      if (c->name == child) out.push_back(c.get());
    return out;
  }
  std::set<std::string> texts(const std::string& child) const {
    std::set<std::string> out;
    for (const auto* c : all(child)) out.insert(trim(c->text));
    return out;
  }
};

class XmlReader {
 public:
  XmlReader(std::string text, std::string file) : s_(std::move(text)), file_(std::move(file)) {}

  std::unique_ptr<Element> document() {
    skip_misc();
    if (!starts_with("<")) fail("expected the root element");
    auto root = element();
    skip_misc();
    if (i_ != s_.size()) fail("expected nothing but comments after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    const auto line = 1 + std::count(s_.begin(), s_.begin() + std::min(i_, s_.size()), '\n');
    throw std::runtime_error(file_ + ":" + std::to_string(line) + ": " + what);
  }
  bool starts_with(const std::string& p) const { return s_.compare(i_, p.size(), p) == 0; }
  void skip_space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void skip_past(const std::string& end, const std::string& what) {
    const auto at = s_.find(end, i_);
    if (at == std::string::npos) fail("unterminated " + what);
    i_ = at + end.size();
  }
  // Skips one comment or processing instruction (<?xml ...?>, <?xml-model ...?>)
  // at the cursor; false when there is none. DTDs and CDATA are refused.
  bool skip_markup() {
    if (starts_with("<!--")) {
      skip_past("-->", "comment");
    } else if (starts_with("<?")) {
      skip_past("?>", "processing instruction");
    } else if (starts_with("<!")) {
      fail("DTDs and CDATA sections are not supported");
    } else {
      return false;
    }
    return true;
  }
  // White space, comments and processing instructions.
  void skip_misc() {
    for (;;) {
      skip_space();
      if (!skip_markup()) {
        return;
      }
    }
  }
  std::string name() {
    const auto b = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' ||
                              s_[i_] == '-' || s_[i_] == '.' || s_[i_] == ':'))
      ++i_;
    if (i_ == b) fail("expected a name");
    return s_.substr(b, i_ - b);
  }
  std::string decode(const std::string& raw) const {
    static const std::map<std::string, char> entities{
        {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
    std::string out;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] != '&') {
        out += raw[k];
        continue;
      }
      const auto semi = raw.find(';', k);
      const auto it = semi == std::string::npos ? entities.end()
                                                : entities.find(raw.substr(k + 1, semi - k - 1));
      if (it == entities.end()) fail("unsupported entity in '" + raw + "'");
      out += it->second;
      k = semi;
    }
    return out;
  }
  std::unique_ptr<Element> element() {
    ++i_;  // '<'
    auto e = std::make_unique<Element>();
    e->name = name();
    for (;;) {
      skip_space();
      if (starts_with("/>")) {
        i_ += 2;
        return e;
      }
      if (starts_with(">")) {
        ++i_;
        break;
      }
      const std::string attribute = name();
      skip_space();
      if (!starts_with("=")) fail("expected '=' after the attribute " + attribute);
      ++i_;
      skip_space();
      if (i_ >= s_.size() || (s_[i_] != '"' && s_[i_] != '\'')) fail("expected a quoted value");
      const char quote = s_[i_++];
      const auto end = s_.find(quote, i_);
      if (end == std::string::npos) fail("unterminated attribute value");
      if (!e->attributes.emplace(attribute, decode(s_.substr(i_, end - i_))).second)
        fail("attribute " + attribute + " given twice");
      i_ = end + 1;
    }
    for (;;) {
      const auto lt = s_.find('<', i_);
      if (lt == std::string::npos) fail("element <" + e->name + "> is not closed");
      e->text += decode(s_.substr(i_, lt - i_));
      i_ = lt;
      if (starts_with("</")) {
        i_ += 2;
        const std::string closing = name();
        if (closing != e->name)
          fail("</" + closing + "> closes <" + e->name + ">; expected </" + e->name + ">");
        skip_space();
        if (!starts_with(">")) fail("expected '>'");
        ++i_;
        return e;
      }
      if (!skip_markup()) e->children.push_back(element());
    }
  }

  std::string s_;
  std::string file_;
  std::size_t i_ = 0;
};

std::unique_ptr<Element> parse_xml(const std::string& text, const std::string& file = "test") {
  return XmlReader(text, file).document();
}

std::unique_ptr<Element> package_xml() {
  const fs::path p = kPackageDir / "package.xml";
  return parse_xml(read(p), p.string());
}

// --- CMake files: comments removed, then each command as its name and arguments.
struct Command {
  std::string name;
  std::vector<std::string> args;  // quotes removed
};

std::vector<Command> cmake_commands(const fs::path& file) {
  const std::string text = read(file);
  std::string code;
  bool quoted = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (text[k] == '"') quoted = !quoted;
    if (text[k] == '#' && !quoted) {
      while (k < text.size() && text[k] != '\n') ++k;
      if (k < text.size()) code += '\n';
      continue;
    }
    code += text[k];
  }
  std::vector<Command> out;
  const std::regex command(R"(([A-Za-z_][A-Za-z0-9_]*)\s*\(([^()]*)\))");
  const std::regex arg(R"re("([^"]*)"|([^\s"]+))re");
  for (auto it = std::sregex_iterator(code.begin(), code.end(), command);
       it != std::sregex_iterator(); ++it) {
    Command c{(*it)[1].str(), {}};
    std::transform(c.name.begin(), c.name.end(), c.name.begin(),
                   [](unsigned char ch) { return std::tolower(ch); });
    const std::string args = (*it)[2].str();
    for (auto a = std::sregex_iterator(args.begin(), args.end(), arg); a != std::sregex_iterator();
         ++a)
      c.args.push_back((*a)[1].matched ? (*a)[1].str() : (*a)[2].str());
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Command> find(const std::vector<Command>& cmds, const std::string& name) {
  std::vector<Command> out;
  std::copy_if(cmds.begin(), cmds.end(), std::back_inserter(out),
               [&](const Command& c) { return c.name == name; });
  return out;
}

// "msg/<Type>.msg" of every .msg file of the package.
std::set<std::string> msg_files() {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(kPackageDir / "msg"))
    if (e.is_regular_file() && e.path().extension() == ".msg")
      out.insert("msg/" + e.path().filename().string());
  return out;
}

// The other packages whose types the package's .msg files use.
std::set<std::string> used_packages() {
  std::set<std::string> out;
  for (const auto& rel : msg_files()) {
    const std::string type = "fahv_msgs/msg/" + fs::path(rel).stem().string();
    for (const auto& f : fahv::recording::parse_msg(type, read(kPackageDir / rel)).fields) {
      if (f.primitive != fahv::recording::Primitive::none) continue;
      const std::string pkg = f.complex.substr(0, f.complex.find('/'));
      if (pkg != "fahv_msgs") out.insert(pkg);
    }
  }
  return out;
}

using Set = std::set<std::string>;

TEST(XmlReader, ReadsWhatPackageXmlUsesAndRejectsMalformedXml) {
  const auto e = parse_xml(
      "<?xml version=\"1.0\"?>\n<!-- c -->\n<a x='1' y=\"&lt;2&gt;\"><b>t &amp; u</b><c/>"
      "<!-- inner --><b> v </b></a>\n");
  EXPECT_EQ(e->name, "a");
  EXPECT_EQ(e->attributes.at("x"), "1");
  EXPECT_EQ(e->attributes.at("y"), "<2>");
  EXPECT_EQ(e->texts("b"), (Set{"t & u", "v"}));
  EXPECT_EQ(e->all("c").size(), 1u);
  for (const char* bad : {"<a><b></a></b>", "<a>", "<a></a><b/>", "<a x=1/>", "<a>&nbsp;</a>",
                          "<a x='1' x='2'/>", "<a><![CDATA[x]]></a>", "text"}) {
    EXPECT_THROW(parse_xml(bad), std::runtime_error) << bad;
  }
  try {
    parse_xml("<a>\n<b>\n</c></a>", "f.xml");
    FAIL();
  } catch (const std::runtime_error& err) {
    EXPECT_EQ(std::string(err.what()), "f.xml:3: </c> closes <b>; expected </b>");
  }
}

TEST(FahvMsgsPackage, PackageXmlIsAFormat3ManifestOfFahvMsgs) {
  const auto pkg = package_xml();
  ASSERT_EQ(pkg->name, "package");
  EXPECT_EQ(pkg->attributes, (std::map<std::string, std::string>{{"format", "3"}}));
  EXPECT_EQ(pkg->texts("name"), Set{"fahv_msgs"});
  EXPECT_EQ(kPackageDir.filename(), "fahv_msgs")
      << "colcon expects the folder named as the package";
  EXPECT_EQ(pkg->texts("version"), Set{FAHV_PROJECT_VERSION})
      << "the package version follows project(fahvsim VERSION ...)";
  ASSERT_EQ(pkg->all("description").size(), 1u);
  EXPECT_FALSE(trim(pkg->all("description")[0]->text).empty());
  ASSERT_GE(pkg->all("maintainer").size(), 1u);
  for (const auto* m : pkg->all("maintainer")) {
    EXPECT_FALSE(trim(m->text).empty());
    EXPECT_NE(
        m->attributes.count("email") ? m->attributes.at("email").find('@') : std::string::npos,
        std::string::npos)
        << "a maintainer needs an email attribute";
  }
  ASSERT_EQ(pkg->all("license").size(), 1u);
  EXPECT_FALSE(trim(pkg->all("license")[0]->text).empty());

  // REP 149, format 3: name, version, description, maintainer(s), license(s)
  // first and in this order, then any of the other format 3 tags.
  const Set head{"name", "version", "description", "maintainer", "license"};
  const Set others{"url",
                   "author",
                   "buildtool_depend",
                   "buildtool_export_depend",
                   "build_depend",
                   "build_export_depend",
                   "depend",
                   "exec_depend",
                   "test_depend",
                   "doc_depend",
                   "conflict",
                   "replace",
                   "export",
                   "group_depend",
                   "member_of_group"};
  std::string first;  // the names of the leading head tags, space-separated
  std::size_t k = 0;
  for (; k < pkg->children.size() && head.count(pkg->children[k]->name); ++k)
    first += pkg->children[k]->name + " ";
  EXPECT_TRUE(
      std::regex_match(first, std::regex("name version description (maintainer )+(license )+")))
      << "package.xml starts with <" << first
      << ">; expected name, version, description, "
         "maintainer(s), license(s) in this order";
  for (; k < pkg->children.size(); ++k)
    EXPECT_EQ(others.count(pkg->children[k]->name), 1u)
        << "<" << pkg->children[k]->name << "> after the license is not a format 3 tag there";
}

TEST(FahvMsgsPackage, PackageXmlHasWhatARosidlInterfacePackageNeeds) {
  const auto pkg = package_xml();
  EXPECT_EQ(pkg->texts("buildtool_depend"), (Set{"ament_cmake", "rosidl_default_generators"}));
  EXPECT_EQ(pkg->texts("exec_depend"), Set{"rosidl_default_runtime"});
  EXPECT_EQ(pkg->texts("member_of_group"), Set{"rosidl_interface_packages"})
      << "rosidl refuses to generate interfaces outside this group";
  EXPECT_EQ(pkg->texts("depend"), used_packages())
      << "<depend> must name exactly the packages whose types the .msg files use";
  EXPECT_TRUE(pkg->all("build_depend").empty() && pkg->all("build_export_depend").empty())
      << "dependencies are given as <depend> (build, export and exec)";
  ASSERT_EQ(pkg->all("export").size(), 1u);
  EXPECT_EQ(pkg->all("export")[0]->texts("build_type"), Set{"ament_cmake"});
}

TEST(FahvMsgsPackage, CMakeListsGeneratesExactlyEveryMsgFile) {
  const auto cmds = cmake_commands(kPackageDir / "CMakeLists.txt");
  const auto project = find(cmds, "project");
  ASSERT_EQ(project.size(), 1u);
  EXPECT_EQ(project[0].args.at(0), "fahv_msgs");

  const auto gen = find(cmds, "rosidl_generate_interfaces");
  ASSERT_EQ(gen.size(), 1u);
  const auto& args = gen[0].args;
  ASSERT_FALSE(args.empty());
  EXPECT_EQ(args[0], "${PROJECT_NAME}");
  const Set keywords{"DEPENDENCIES", "LIBRARY_NAME", "ADD_LINTER_TESTS", "SKIP_INSTALL",
                     "SKIP_GROUP_MEMBERSHIP_CHECK"};
  std::vector<std::string> files;
  std::size_t k = 1;
  for (; k < args.size() && !keywords.count(args[k]); ++k) files.push_back(args[k]);
  const Set listed(files.begin(), files.end());
  EXPECT_EQ(listed.size(), files.size()) << "a .msg file is listed twice";
  EXPECT_EQ(listed, msg_files()) << "rosidl_generate_interfaces must list every msg/*.msg of "
                                 << kPackageDir << ", no more, no fewer";

  Set dependencies;
  if (k < args.size() && args[k] == "DEPENDENCIES")
    for (++k; k < args.size() && !keywords.count(args[k]); ++k) dependencies.insert(args[k]);
  EXPECT_EQ(dependencies, used_packages())
      << "DEPENDENCIES must name exactly the packages whose types the .msg files use";

  Set found;
  for (const auto& c : find(cmds, "find_package")) {
    EXPECT_NE(std::find(c.args.begin(), c.args.end(), "REQUIRED"), c.args.end()) << c.args.at(0);
    found.insert(c.args.at(0));
  }
  Set expected_found{"ament_cmake", "rosidl_default_generators"};
  for (const auto& d : used_packages()) expected_found.insert(d);
  EXPECT_EQ(found, expected_found);

  const auto exports = find(cmds, "ament_export_dependencies");
  ASSERT_EQ(exports.size(), 1u);
  EXPECT_EQ(exports[0].args, std::vector<std::string>{"rosidl_default_runtime"});
  ASSERT_FALSE(cmds.empty());
  EXPECT_EQ(cmds.back().name, "ament_package") << "ament_package() must be the last command";
}

TEST(FahvMsgsPackage, DoesNotRedefineRos2sOwnTypes) {
  // builtin_interfaces/Time and rosgraph_msgs/Clock live beside fahv_msgs under
  // idl/ for fahvsim's build; a ROS 2 workspace has the real packages.
  for (const auto& f : msg_files()) {
    EXPECT_NE(f, "msg/Time.msg");
    EXPECT_NE(f, "msg/Clock.msg");
  }
  EXPECT_EQ(used_packages().count("fahv_msgs"), 0u);
  EXPECT_EQ(used_packages(), Set{"builtin_interfaces"});
}

TEST(FahvMsgsPackage, FahvsimsBuildNeverEntersThePackageFolder) {
  // Its CMakeLists.txt needs ROS 2 (ament_cmake); the plain build must not.
  const auto cmds = cmake_commands(fs::path(FAHV_IDL_SOURCE_DIR) / "CMakeLists.txt");
  ASSERT_FALSE(cmds.empty());
  EXPECT_TRUE(find(cmds, "add_subdirectory").empty());
  for (const auto& c : cmds)
    for (const auto& a : c.args)
      EXPECT_EQ(a.find("fahv_msgs/CMakeLists.txt"), std::string::npos)
          << c.name << "(" << a << ") in idl/CMakeLists.txt";
  for (const char* name : {"ament_package", "rosidl_generate_interfaces"})
    EXPECT_TRUE(find(cmds, name).empty()) << name;
}

}  // namespace
