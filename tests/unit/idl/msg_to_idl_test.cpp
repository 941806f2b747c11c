// idl/msg_to_idl.cmake, the .msg -> .idl generator, run as the build runs it
// (cmake -P) on small .msg fixtures: each supported construct gives the exact
// IDL text rosidl's mapping asks for, and each unsupported one the exact error
// line, naming the file and the line, with no .idl written.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "child_process.hpp"

namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

// A fresh folder with msg/ (the .msg tree) and idl/ (the generator's output).
class MsgToIdl : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           (std::string("fahv_msg_to_idl_") + info->name() + "_" + std::to_string(rd() % 1000000));
    fs::remove_all(dir_);
    fs::create_directories(msg_root());
    fs::create_directories(idl_root());
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  fs::path msg_root() const { return dir_ / "msg"; }
  fs::path idl_root() const { return dir_ / "idl"; }
  std::string msg_path(const std::string& rel) const { return (msg_root() / rel).string(); }

  // Writes the fixtures (relative path -> text) and runs the generator on them.
  struct Run {
    int exit_code;
    std::string output;  // stdout and stderr
  };
  Run generate(const std::map<std::string, std::string>& files) {
    std::string list;
    for (const auto& [rel, text] : files) {
      write(msg_root() / rel, text);
      list += (list.empty() ? "" : ";") + rel;
    }
    return run(list);
  }
  Run run(const std::string& msg_files) {
    const fs::path log = dir_ / "generator.log";
    fahv::testing::ChildProcess p(
        "msg_to_idl",
        {FAHV_CMAKE_COMMAND, "-DMSG_ROOT=" + msg_root().string(), "-DMSG_FILES=" + msg_files,
         "-DIDL_ROOT=" + idl_root().string(), "-P", FAHV_MSG_TO_IDL},
        log);
    const auto code = p.wait_for(std::chrono::seconds(60));
    if (!code) throw std::runtime_error("msg_to_idl.cmake did not finish within 60 s");
    return {*code, read(log)};
  }
  // The error lines the generator printed ("<file>:<line>: error: ..."), in order.
  static std::vector<std::string> error_lines(const std::string& output) {
    std::vector<std::string> out;
    std::size_t at = 0;
    while (at < output.size()) {
      auto nl = output.find('\n', at);
      if (nl == std::string::npos) nl = output.size();
      const std::string line = output.substr(at, nl - at);
      if (line.find(": error: ") != std::string::npos) out.push_back(line);
      at = nl + 1;
    }
    return out;
  }
  std::vector<fs::path> idl_files() const {
    std::vector<fs::path> out;
    for (const auto& e : fs::recursive_directory_iterator(idl_root()))
      if (e.is_regular_file()) out.push_back(fs::relative(e.path(), idl_root()));
    std::sort(out.begin(), out.end());
    return out;
  }

  fs::path dir_;
};

TEST_F(MsgToIdl, EveryPrimitiveMapsAsRosidlMapsIt) {
  const auto r = generate({{"demo_msgs/msg/Primitives.msg",
                            "bool a_bool\n"
                            "byte a_byte\n"
                            "char a_char\n"
                            "int8 a_int8\n"
                            "uint8 a_uint8\n"
                            "int16 a_int16\n"
                            "uint16 a_uint16\n"
                            "int32 a_int32\n"
                            "uint32 a_uint32\n"
                            "int64 a_int64\n"
                            "uint64 a_uint64\n"
                            "float32 a_float32\n"
                            "float64 a_float64\n"}});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read(idl_root() / "demo_msgs/msg/Primitives.idl"),
            "// Generated from demo_msgs/msg/Primitives.msg by idl/msg_to_idl.cmake at build "
            "time; edit the .msg file.\n"
            "\n"
            "module demo_msgs {\n"
            "  module msg {\n"
            "    struct Primitives {\n"
            "      boolean a_bool;\n"
            "      octet a_byte;\n"
            "      uint8 a_char;\n"
            "      int8 a_int8;\n"
            "      uint8 a_uint8;\n"
            "      int16 a_int16;\n"
            "      uint16 a_uint16;\n"
            "      int32 a_int32;\n"
            "      uint32 a_uint32;\n"
            "      int64 a_int64;\n"
            "      uint64 a_uint64;\n"
            "      float a_float32;\n"
            "      double a_float64;\n"
            "    };\n"
            "  };\n"
            "};\n");
}

TEST_F(MsgToIdl, ArraysNestedTypesCommentsAndBlankLines) {
  const auto r = generate({
      {"other_msgs/msg/Stamp.msg", "int32 sec\n"},
      {"demo_msgs/msg/Inner.msg", "# file comment\nuint8 code\n"},
      {"demo_msgs/msg/Outer.msg",
       "# A file-level comment; with [brackets and a ; semicolon\n"
       "\n"
       "other_msgs/Stamp stamp   # [s] a trailing comment, [unbalanced\n"
       "   # an indented comment line\n"
       "float64[9] x\t# tab before the comment\n"
       "Inner inner\n"
       "demo_msgs/Inner[3] inners\r\n"
       "uint8[016]  padded_size   \n"
       "\n"
       "Inner[2] more"},  // no final newline
  });
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Includes once each, sorted, as rosidl writes them; arrays inline.
  EXPECT_EQ(read(idl_root() / "demo_msgs/msg/Outer.idl"),
            "// Generated from demo_msgs/msg/Outer.msg by idl/msg_to_idl.cmake at build time; "
            "edit the .msg file.\n"
            "#include \"demo_msgs/msg/Inner.idl\"\n"
            "#include \"other_msgs/msg/Stamp.idl\"\n"
            "\n"
            "module demo_msgs {\n"
            "  module msg {\n"
            "    struct Outer {\n"
            "      other_msgs::msg::Stamp stamp;\n"
            "      double x[9];\n"
            "      demo_msgs::msg::Inner inner;\n"
            "      demo_msgs::msg::Inner inners[3];\n"
            "      uint8 padded_size[16];\n"
            "      demo_msgs::msg::Inner more[2];\n"
            "    };\n"
            "  };\n"
            "};\n");
  EXPECT_EQ(idl_files(),
            (std::vector<fs::path>{"demo_msgs/msg/Inner.idl", "demo_msgs/msg/Outer.idl",
                                   "other_msgs/msg/Stamp.idl"}));
}

TEST_F(MsgToIdl, AMessageWithoutFieldsGetsRosidlsPlaceholderMember) {
  const auto r = generate({{"demo_msgs/msg/Empty.msg", "# nothing but a comment\n"}});
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read(idl_root() / "demo_msgs/msg/Empty.idl"),
            "// Generated from demo_msgs/msg/Empty.msg by idl/msg_to_idl.cmake at build time; "
            "edit the .msg file.\n"
            "\n"
            "module demo_msgs {\n"
            "  module msg {\n"
            "    struct Empty {\n"
            "      boolean structure_needs_at_least_one_member;\n"
            "    };\n"
            "  };\n"
            "};\n");
}

TEST_F(MsgToIdl, RemovesIdlOfRemovedMessagesAndKeepsUnchangedFilesUntouched) {
  write(idl_root() / "demo_msgs/msg/Gone.idl", "stale\n");
  ASSERT_EQ(generate({{"demo_msgs/msg/Kept.msg", "uint8 a\n"}}).exit_code, 0);
  EXPECT_EQ(idl_files(), (std::vector<fs::path>{"demo_msgs/msg/Kept.idl"}));

  // A second run with the same input leaves the file as it is (no new time
  // stamp for make to see), a changed input rewrites it.
  const fs::path kept = idl_root() / "demo_msgs/msg/Kept.idl";
  const auto old_time = fs::file_time_type::clock::now() - std::chrono::hours(1);
  fs::last_write_time(kept, old_time);
  ASSERT_EQ(run("demo_msgs/msg/Kept.msg").exit_code, 0);
  EXPECT_EQ(fs::last_write_time(kept), old_time);
  write(msg_root() / "demo_msgs/msg/Kept.msg", "uint16 a\n");
  ASSERT_EQ(run("demo_msgs/msg/Kept.msg").exit_code, 0);
  EXPECT_NE(read(kept).find("      uint16 a;\n"), std::string::npos) << read(kept);
}

// One unsupported or invalid line in demo_msgs/msg/Bad.msg (after a valid
// first line) and the error it must give, after "<file>:2: error: ".
struct BadLine {
  const char* label;
  const char* line;
  const char* error;
};

class MsgToIdlRejects : public MsgToIdl, public ::testing::WithParamInterface<BadLine> {};

TEST_P(MsgToIdlRejects, WithTheFileTheLineAndWhatWasExpected) {
  const BadLine& c = GetParam();
  const auto r = generate({{"demo_msgs/msg/Good.msg", "uint8 a\n"},
                           {"demo_msgs/msg/Bad.msg", std::string("uint8 ok\n") + c.line + "\n"}});
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_EQ(error_lines(r.output),
            std::vector<std::string>{msg_path("demo_msgs/msg/Bad.msg") + ":2: error: " + c.error})
      << r.output;
  EXPECT_NE(r.output.find("msg_to_idl.cmake: 1 error(s) in the .msg files above; no .idl file "
                          "written."),
            std::string::npos)
      << r.output;
  EXPECT_TRUE(idl_files().empty()) << "no .idl file may be written when a .msg file is invalid";
}

INSTANTIATE_TEST_SUITE_P(
    Constructs, MsgToIdlRejects,
    ::testing::Values(
        BadLine{"UnboundedArray", "float64[] x",
                "the unbounded array 'float64[]' is not supported (fahvsim's messages are "
                "fixed-size); expected a fixed-size array TYPE[N]"},
        BadLine{"BoundedArray", "float64[<=3] x",
                "the bounded array 'float64[<=3]' is not supported (fahvsim's messages are "
                "fixed-size); expected a fixed-size array TYPE[N]"},
        BadLine{"ZeroSize", "float64[0] x",
                "the array size '0' of 'float64[0]' is invalid; expected an integer from 1 to "
                "999999999"},
        BadLine{"NonNumericSize", "float64[N] x",
                "the array size 'N' of 'float64[N]' is invalid; expected an integer from 1 to "
                "999999999"},
        BadLine{"NoOpeningBracket", "float64] x",
                "the type 'float64]' ends with ']' but has no '['; expected TYPE or TYPE[N]"},
        BadLine{"String", "string name",
                "the string type 'string' is not supported (fahvsim's messages are fixed-size); "
                "expected a primitive such as uint8[N] or a message type"},
        BadLine{"BoundedString", "string<=8 name",
                "the string type 'string<=8' is not supported (fahvsim's messages are "
                "fixed-size); expected a primitive such as uint8[N] or a message type"},
        BadLine{"WideStringArray", "wstring[2] names",
                "the string type 'wstring' is not supported (fahvsim's messages are fixed-size); "
                "expected a primitive such as uint8[N] or a message type"},
        BadLine{"Constant", "uint8 MAX=3",
                "'uint8 MAX=3' is a constant, which is not supported; expected a field 'TYPE "
                "NAME'"},
        BadLine{"DefaultValue", "uint8 level 3",
                "'uint8 level 3' gives the default value '3', which is not supported; expected "
                "'TYPE NAME' alone"},
        BadLine{"Ros1Time", "time t",
                "the ROS 1 type 'time' is not supported; expected builtin_interfaces/Time or "
                "builtin_interfaces/Duration"},
        BadLine{"NoName", "uint8", "'uint8' has no field name; expected 'TYPE NAME'"},
        BadLine{"LeadingWhiteSpace", "  uint8 x",
                "'uint8 x' starts with white space; expected the type at the start of the line, "
                "as rosidl requires"},
        BadLine{"UnknownType", "Nope x",
                "the type 'demo_msgs/Nope' is not defined by any of the .msg files; expected "
                "one of: demo_msgs/Bad, demo_msgs/Good"},
        BadLine{"MsgInTypeName", "demo_msgs/msg/Good x",
                "the type 'demo_msgs/msg/Good' is invalid; expected a primitive, 'Type' or "
                "'package/Type' (a .msg file names no 'msg/' part)"},
        BadLine{"BadPackage", "Demo/Good x",
                "the package name 'Demo' of the type 'Demo/Good' is invalid; expected a "
                "lower-case letter, then lower-case letters, digits and single underscores, not "
                "ending with one (rosidl's ^[a-z][a-z0-9_]*$ without __ or a trailing _)"},
        BadLine{"LowerCaseType", "float x",
                "'float' is neither a primitive type nor a valid message type name; expected a "
                "primitive (bool, byte, char, int8, uint8, int16, uint16, int32, uint32, int64, "
                "uint64, float32, float64) or a message type of an upper-case letter, then "
                "letters and digits (rosidl's ^[A-Z][A-Za-z0-9]*$)"},
        BadLine{"ContainsItself", "Bad inner",
                "the type 'demo_msgs/Bad' contains itself, which has no fixed size; expected "
                "another type"},
        BadLine{"UpperCaseField", "float64 Phi",
                "the field name 'Phi' is invalid; expected a lower-case letter, then lower-case "
                "letters, digits and single underscores, not ending with one (rosidl's "
                "^[a-z][a-z0-9_]*$ without __ or a trailing _)"},
        BadLine{"DoubleUnderscore", "float64 rho__hat",
                "the field name 'rho__hat' is invalid; expected a lower-case letter, then "
                "lower-case letters, digits and single underscores, not ending with one "
                "(rosidl's ^[a-z][a-z0-9_]*$ without __ or a trailing _)"},
        BadLine{"TrailingUnderscore", "float64 rho_",
                "the field name 'rho_' is invalid; expected a lower-case letter, then lower-case "
                "letters, digits and single underscores, not ending with one (rosidl's "
                "^[a-z][a-z0-9_]*$ without __ or a trailing _)"},
        BadLine{"IdlKeyword", "uint8 module",
                "the field name 'module' is an IDL keyword; expected another name"},
        BadLine{"DuplicateField", "uint16 ok",
                "the field name 'ok' is used twice; expected each field once"}),
    [](const auto& info) { return std::string(info.param.label); });

TEST_F(MsgToIdl, ReportsEveryErrorOfEveryFileAtOnce) {
  const auto r = generate({{"demo_msgs/msg/A.msg", "string s\nuint8 ok\nuint8[] v\n"},
                           {"demo_msgs/msg/B.msg", "uint8 X=1\n"}});
  EXPECT_NE(r.exit_code, 0);
  const std::string a = msg_path("demo_msgs/msg/A.msg");
  EXPECT_EQ(error_lines(r.output),
            (std::vector<std::string>{
                a + ":1: error: the string type 'string' is not supported (fahvsim's messages are "
                    "fixed-size); expected a primitive such as uint8[N] or a message type",
                a + ":3: error: the unbounded array 'uint8[]' is not supported (fahvsim's "
                    "messages are fixed-size); expected a fixed-size array TYPE[N]",
                msg_path("demo_msgs/msg/B.msg") +
                    ":1: error: 'uint8 X=1' is a constant, which is not supported; expected a "
                    "field 'TYPE NAME'"}))
      << r.output;
  EXPECT_NE(r.output.find("3 error(s)"), std::string::npos) << r.output;
}

TEST_F(MsgToIdl, RejectsACycleOfNestedTypesAtTheFieldThatCloseIt) {
  const auto r = generate({{"demo_msgs/msg/A.msg", "uint8 ok\nB b\n"},
                           {"demo_msgs/msg/B.msg", "A[2] a\n"},
                           {"demo_msgs/msg/C.msg", "uint8 fine\n"}});
  EXPECT_NE(r.exit_code, 0);
  const std::string cycle =
      "is in or contains a cycle of nested types (among demo_msgs/A, demo_msgs/B), which has no "
      "fixed size; expected types that do not contain themselves";
  EXPECT_EQ(error_lines(r.output),
            (std::vector<std::string>{
                msg_path("demo_msgs/msg/A.msg") + ":2: error: the type 'demo_msgs/B' " + cycle,
                msg_path("demo_msgs/msg/B.msg") + ":1: error: the type 'demo_msgs/A' " + cycle}))
      << r.output;
  EXPECT_TRUE(idl_files().empty());
}

TEST_F(MsgToIdl, RejectsPathsAndTypeNamesRosidlRejects) {
  write(msg_root() / "demo_msgs/msg/lower.msg", "uint8 a\n");
  write(msg_root() / "demo_msgs/srv/Srv.msg", "uint8 a\n");
  write(msg_root() / "Demo/msg/Fine.msg", "uint8 a\n");
  const auto r =
      run("demo_msgs/msg/lower.msg;demo_msgs/srv/Srv.msg;Demo/msg/Fine.msg;"
          "demo_msgs/msg/Missing.msg");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_EQ(
      error_lines(r.output),
      (std::vector<std::string>{
          msg_path("demo_msgs/msg/lower.msg") +
              ": error: the message name 'lower' is invalid; expected an upper-case letter, then "
              "letters and digits (rosidl's ^[A-Z][A-Za-z0-9]*$)",
          msg_path("demo_msgs/srv/Srv.msg") +
              ": error: the path 'demo_msgs/srv/Srv.msg' is not a message file; expected "
              "<package>/msg/<Type>.msg",
          msg_path("Demo/msg/Fine.msg") +
              ": error: the package name 'Demo' is invalid; expected a lower-case letter, then "
              "lower-case letters, digits and single underscores, not ending with one (rosidl's "
              "^[a-z][a-z0-9_]*$ without __ or a trailing _)",
          msg_path("demo_msgs/msg/Missing.msg") + ": error: the file does not exist"}))
      << r.output;
}

}  // namespace
