// The one YAML reader: loading, places, unknown keys, scalar types and the YAML 1.2 boolean
// policy, and structs read through their `visit` declaration.
#include "config/reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace msh::config {
namespace {

// The message of the InputError `f` throws ("" when it throws nothing).
template <typename F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

struct Motor {
  double kv = 100.0;
  int poles = 14;
  template <class A>
  void visit(A& a) {
    a("kv", &kv, Range{1.0, 5000.0});
    a("poles", &poles, Range{2, 64});
  }
};

struct Rig {
  std::string name = "rig";
  bool armed = false;
  std::uint64_t seed = 1;
  Motor motor;
  std::vector<Motor> spares;
  std::vector<double> gains;
  template <class A>
  void visit(A& a) {
    a("name", &name);
    a("armed", &armed);
    a("seed", &seed);
    a("motor", &motor);
    a("spares", &spares);
    a("gains", &gains);
  }
};

Rig read_rig(const std::string& text) {
  Rig r;
  read_struct(Node::parse(text, "rig.yaml"), &r, "");
  return r;
}

TEST(ConfigReader, SyntaxErrorNamesFileLineColumn) {
  const std::string e = error_of([] { (void)Node::parse("a: [1,\n", "bad.yaml"); });
  EXPECT_EQ(e.rfind("bad.yaml:2:1: YAML syntax error: ", 0), 0U) << e;
}

TEST(ConfigReader, MissingFileIsAnInputError) {
  EXPECT_EQ(error_of([] { (void)Node::load_file("/nonexistent/x.yaml"); }),
            "/nonexistent/x.yaml: no such file");
}

TEST(ConfigReader, LoadsAFileAndPlacesNodes) {
  const auto path = std::filesystem::temp_directory_path() / "msh_config_reader_load.yaml";
  std::ofstream(path) << "a:\n  b: 3\n";
  const Node root = Node::load_file(path.string());
  EXPECT_EQ(root["a"]["b"].where(), path.string() + ":2:6");
  EXPECT_EQ(root["a"]["b"].as<int>("b"), 3);
  EXPECT_FALSE(root["c"]);
  EXPECT_EQ(root["c"].where(), path.string());  // absent: the file only
}

TEST(ConfigReader, RequireMapRefusesUnknownKeysAtTheirPlace) {
  const Node n = Node::parse("x: 1\ncolour: red\n", "m.yaml");
  EXPECT_EQ(error_of([&] {
              n.require_map("thing", {"x", "y"});
            }),
            "m.yaml:2:1: thing: unknown key 'colour' (allowed: x, y)");
  EXPECT_EQ(error_of([&] { n["x"].require_map("x", {}); }), "m.yaml:1:4: x: expected a map");
}

TEST(ConfigReader, ScalarTypeErrorsAreClear) {
  const Node n = Node::parse("i: 2.5\nd: fast\nl: [1]\nq: \"3\"\nu: -1\n", "t.yaml");
  EXPECT_EQ(error_of([&] { (void)n["i"].as<int>("i"); }),
            "t.yaml:1:4: i: cannot read '2.5' as an integer");
  EXPECT_EQ(error_of([&] { (void)n["d"].as<double>("d"); }),
            "t.yaml:2:4: d: cannot read 'fast' as a number");
  EXPECT_EQ(error_of([&] { (void)n["l"].as<double>("l"); }), "t.yaml:3:4: l: expected a scalar");
  EXPECT_EQ(error_of([&] { (void)n["q"].as<double>("q"); }),
            "t.yaml:4:4: q: cannot read '3' as a number (quoted: a string)");
  EXPECT_EQ(error_of([&] { (void)n["u"].as<std::uint64_t>("u"); }),
            "t.yaml:5:4: u: cannot read '-1' as a non-negative integer");
  EXPECT_EQ(n["q"].as<std::string>("q"), "3");
  EXPECT_DOUBLE_EQ(Node::parse("+1.5e3", "x").as<double>("x"), 1500.0);
  EXPECT_NE(error_of([] { (void)Node::parse(".inf", "x").as<double>("x"); }), "");
  EXPECT_NE(error_of([] { (void)Node::parse("0x10", "x").as<int>("x"); }), "");
}

TEST(ConfigReader, BooleansAreYaml12Core) {
  for (const char* t : {"true", "True", "TRUE"})
    EXPECT_TRUE(Node::parse(t, "b.yaml").as<bool>("b")) << t;
  for (const char* f : {"false", "False", "FALSE"})
    EXPECT_FALSE(Node::parse(f, "b.yaml").as<bool>("b")) << f;
  for (const char* yaml11 : {"yes", "no", "on", "off", "y", "n", "Yes", "1"}) {
    EXPECT_EQ(error_of([&] { (void)Node::parse(yaml11, "b.yaml").as<bool>("armed"); }),
              std::string("b.yaml:1:1: armed: cannot read '") + yaml11 +
                  "' as a boolean (true or false: YAML 1.2)");
  }
  EXPECT_NE(error_of([] { (void)Node::parse("\"true\"", "b.yaml").as<bool>("b"); }), "");
}

TEST(ConfigReader, MissingRequiredKeyIsReportedAtItsMap) {
  const Node n = Node::parse("top:\n  a: 1\n", "r.yaml");
  EXPECT_EQ(error_of([&] { (void)n["top"].need<int>("b"); }),
            "r.yaml:2:3: missing required key 'b'");
  EXPECT_EQ(n["top"].need<int>("a"), 1);
  EXPECT_EQ(n["top"].get<int>("b", 7), 7);
}

TEST(ConfigReader, NumberInChecksTheRange) {
  const Node n = Node::parse("v: 12\n", "n.yaml");
  EXPECT_DOUBLE_EQ(n.number_in("v", 0.0, 0.0, 20.0), 12.0);
  EXPECT_DOUBLE_EQ(n.number_in("w", 3.0, 0.0, 20.0), 3.0);
  EXPECT_EQ(error_of([&] { (void)n.number_in("v", 0.0, 0.0, 10.0); }),
            "n.yaml:1:4: v: 12 is outside [0.000000, 10.000000]");
}

TEST(ConfigReader, StructReadsDeclaredFieldsAndKeepsDefaults) {
  const Rig r = read_rig(
      "name: bench\narmed: true\nseed: 18446744073709551615\nmotor: {kv: 920}\n"
      "spares: [{poles: 12}, {}]\ngains: [1, 2.5]\n");
  EXPECT_EQ(r.name, "bench");
  EXPECT_TRUE(r.armed);
  EXPECT_EQ(r.seed, 18446744073709551615ULL);
  EXPECT_DOUBLE_EQ(r.motor.kv, 920.0);
  EXPECT_EQ(r.motor.poles, 14);  // absent: the default
  ASSERT_EQ(r.spares.size(), 2U);
  EXPECT_EQ(r.spares[0].poles, 12);
  EXPECT_DOUBLE_EQ(r.spares[1].kv, 100.0);
  EXPECT_EQ(r.gains, (std::vector<double>{1.0, 2.5}));
}

TEST(ConfigReader, StructRefusesUnknownKeysInNestedMaps) {
  EXPECT_EQ(error_of([] { (void)read_rig("name: x\nmotor:\n  kv: 900\n  pols: 3\n"); }),
            "rig.yaml:4:3: motor: unknown key 'pols' (allowed: kv, poles)");
  EXPECT_EQ(error_of([] { (void)read_rig("nam: x\n"); }),
            "rig.yaml:1:1: unknown key 'nam' (allowed: name, armed, seed, motor, spares, gains)");
}

TEST(ConfigReader, StructFieldErrorsNameTheKeyPath) {
  EXPECT_EQ(error_of([] { (void)read_rig("motor: {kv: 9000}\n"); }),
            "rig.yaml:1:13: motor.kv: 9000 is outside [1.000000, 5000.000000]");
  EXPECT_EQ(error_of([] { (void)read_rig("spares: [{poles: two}]\n"); }),
            "rig.yaml:1:18: spares[].poles: cannot read 'two' as an integer");
  EXPECT_EQ(error_of([] { (void)read_rig("armed: yes\n"); }),
            "rig.yaml:1:8: armed: cannot read 'yes' as a boolean (true or false: YAML 1.2)");
  EXPECT_EQ(error_of([] { (void)read_rig("motor: 3\n"); }), "rig.yaml:1:8: motor: expected a map");
  EXPECT_EQ(error_of([] { (void)read_rig("gains: 3\n"); }), "rig.yaml:1:8: gains: expected a list");
}

TEST(ConfigReader, TheSameDeclarationListsTheKeys) {
  EXPECT_EQ(keys_of<Motor>(), (std::vector<std::string>{"kv", "poles"}));
  EXPECT_EQ(keys_of<Rig>().size(), 6U);
}

TEST(ConfigReader, PlacesRecordWhereEachKeyWasRead) {
  Rig r;
  Places places;
  read_struct(Node::parse("motor:\n  kv: 800\n", "p.yaml"), &r, "", &places);
  EXPECT_EQ(places.at("motor"), "p.yaml:2:3");
  EXPECT_EQ(places.at("motor.kv"), "p.yaml:2:7");
}

TEST(ConfigReader, FixedListsOfNumbers) {
  double xyz[3] = {};
  read_numbers(Node::parse("[1, 2.5, -3]", "v.yaml"), xyz, 3, "mean", "[x, y, z]");
  EXPECT_DOUBLE_EQ(xyz[1], 2.5);
  EXPECT_EQ(
      error_of([&] { read_numbers(Node::parse("[1, 2]", "v.yaml"), xyz, 3, "mean", "[x, y, z]"); }),
      "v.yaml:1:1: mean: expected [x, y, z]");
  EXPECT_EQ(error_of([] { (void)read_text_file("/nonexistent/p.yaml", "parameter file"); }),
            "/nonexistent/p.yaml: cannot open parameter file");
}

TEST(ConfigReader, DuplicateKeysAreRefused) {
  EXPECT_EQ(error_of([] { Node::parse("a: 1\na: 2\n", "d.yaml").require_map("m", {"a"}); }),
            "d.yaml:2:1: m: duplicate key 'a'");
  EXPECT_EQ(error_of([] { (void)read_rig("name: a\nname: b\n"); }),
            "rig.yaml:2:1: duplicate key 'name'");
}

TEST(ConfigReader, EmitWithReplacesOneKey) {
  const Node n = Node::parse("name: c\nscenario: ../s.yaml\ntrials: 3\n", "c.yaml");
  EXPECT_EQ(n.emit_with("scenario", "/abs/s.yaml"), "name: c\nscenario: /abs/s.yaml\ntrials: 3");
}

TEST(ConfigReader, ExistingFileResolvesRelativeToTheDocument) {
  const auto dir = std::filesystem::temp_directory_path() / "msh_config_reader_files";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "there.txt") << "x";
  std::ofstream(dir / "doc.yaml") << "a: there.txt\nb: gone.txt\n";
  const Node root = Node::load_file((dir / "doc.yaml").string());
  EXPECT_EQ(root["a"].existing_file("a"), std::filesystem::weakly_canonical(dir / "there.txt"));
  EXPECT_NE(error_of([&] { (void)root["b"].existing_file("b"); }).find(":2:4: b: file '"),
            std::string::npos);
}

}  // namespace
}  // namespace msh::config
