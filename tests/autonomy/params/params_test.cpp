#include "autonomy/params.hpp"

#include <gtest/gtest.h>

#include <string>

#include "autonomy/healthguard/healthguard.hpp"

namespace msh::autonomy {
namespace {

std::string data(const std::string& name) {
  return std::string(MSH_SOURCE_DIR) + "/tests/data/params/" + name;
}

ParameterServer make_server() {
  ParameterServer p;
  HealthguardConfig::declare_parameters(&p);
  p.declare("test.flag", true, "a flag");
  p.declare<std::int64_t>("test.count", 3, 0, 10, "a count");
  p.declare("test.gain", 1.0, 0.0, 10.0, "a gain");
  p.declare("test.label", "none", "a label");
  p.declare<std::vector<double>>("test.gains", {1.0}, 0.0, 5.0, "gains");
  return p;
}

/// The single error message of loading `file` into a fresh server.
std::string load_error(const std::string& file) {
  ParameterServer p = make_server();
  try {
    p.load_yaml_file(data(file));
  } catch (const ParamError& e) {
    EXPECT_EQ(e.errors().size(), 1U) << e.what();
    return e.errors().empty() ? "" : e.errors().front();
  }
  ADD_FAILURE() << file << " loaded without error";
  return "";
}

TEST(ParameterServer, DefaultsAndTypedGetters) {
  ParameterServer p = make_server();
  EXPECT_TRUE(p.get<bool>("test.flag"));
  EXPECT_EQ(p.get<std::int64_t>("test.count"), 3);
  EXPECT_DOUBLE_EQ(p.get<double>("test.gain"), 1.0);
  EXPECT_EQ(p.get<std::string>("test.label"), "none");
  EXPECT_EQ(p.get<std::vector<double>>("test.gains"), std::vector<double>{1.0});
  EXPECT_DOUBLE_EQ(p.get<double>("healthguard.battery.soc_low.trip"), 0.30);
  const auto h = p.handle<double>("test.gain");
  EXPECT_DOUBLE_EQ(p.get(h), 1.0);
  EXPECT_EQ(p.origin("test.gain"), "default");
}

TEST(ParameterServer, DeclarationErrorsAreLogicErrors) {
  ParameterServer p = make_server();
  EXPECT_THROW(p.declare("test.flag", false, "again"), std::logic_error);
  EXPECT_THROW(p.declare("test", 1.0, 0.0, 2.0, "group clash"), std::logic_error);
  EXPECT_THROW(p.declare("test.gain.sub", 1.0, 0.0, 2.0, "inside a param"), std::logic_error);
  EXPECT_THROW(p.declare("Bad Name", 1.0, 0.0, 2.0, "bad"), std::logic_error);
  EXPECT_THROW(p.declare("x.y", 11.0, 0.0, 10.0, "default out of range"), std::logic_error);
  EXPECT_THROW((void)p.get<double>("test.count"), std::logic_error);
  EXPECT_THROW((void)p.get<double>("no.such"), std::logic_error);
  EXPECT_THROW(p.set("test.gain", 11.0), std::invalid_argument);
}

TEST(ParameterServer, LoadsNestedAndDottedKeys) {
  ParameterServer p = make_server();
  p.load_yaml_file(data("good.yaml"));
  EXPECT_DOUBLE_EQ(p.get<double>("healthguard.battery.soc_low.trip"), 0.25);
  EXPECT_DOUBLE_EQ(p.get<double>("healthguard.battery.soc_low.clear"), 0.3);
  EXPECT_DOUBLE_EQ(p.get<double>("healthguard.link.heartbeat_age.trip"), 2.5);
  EXPECT_FALSE(p.get<bool>("test.flag"));
  EXPECT_EQ(p.get<std::int64_t>("test.count"), 7);
  EXPECT_EQ(p.get<std::string>("test.label"), "jezero");
  EXPECT_EQ(p.get<std::vector<double>>("test.gains"), (std::vector<double>{0.5, 1.5, 2.0}));
  EXPECT_EQ(p.origin("test.count"), data("good.yaml") + ":10:10");
  // Untouched values keep their defaults; the module reads them once at init.
  const HealthguardConfig c = HealthguardConfig::from_params(p);
  EXPECT_DOUBLE_EQ(c.monitors[static_cast<std::size_t>(MonitorId::kBatterySocLow)].trip, 0.25);
  EXPECT_DOUBLE_EQ(c.monitors[static_cast<std::size_t>(MonitorId::kLinkHeartbeatAge)].trip, 2.5);
  EXPECT_DOUBLE_EQ(c.monitors[static_cast<std::size_t>(MonitorId::kBatterySocCritical)].trip, 0.15);
}

TEST(ParameterServer, UnknownKeyWithLineAndColumn) {
  EXPECT_EQ(load_error("unknown_key.yaml"),
            data("unknown_key.yaml") + ":3:3: parameter 'test.colour': unknown parameter");
}

TEST(ParameterServer, WrongTypeWithLineAndColumn) {
  EXPECT_EQ(load_error("wrong_type.yaml"),
            data("wrong_type.yaml") +
                ":3:9: parameter 'test.gain': expected a double, got a scalar 'fast'");
}

TEST(ParameterServer, OutOfRangeWithLineAndColumn) {
  EXPECT_EQ(
      load_error("out_of_range.yaml"),
      data("out_of_range.yaml") + ":3:9: parameter 'test.gain': 12.5 out of range [0.0, 10.0]");
}

TEST(ParameterServer, BadListElement) {
  EXPECT_EQ(load_error("bad_list.yaml"),
            data("bad_list.yaml") +
                ":2:16: parameter 'test.gains': list element 1: expected a number, got a "
                "scalar 'abc'");
}

TEST(ParameterServer, IntRejectsFraction) {
  EXPECT_EQ(load_error("int_as_double.yaml"),
            data("int_as_double.yaml") +
                ":2:10: parameter 'test.count': expected an int, got a scalar '2.5'");
}

TEST(ParameterServer, GroupGivenScalar) {
  EXPECT_EQ(load_error("group_scalar.yaml"),
            data("group_scalar.yaml") +
                ":1:7: parameter 'test': is a group of parameters, expected a map, got a scalar");
}

TEST(ParameterServer, DuplicateKey) {
  EXPECT_EQ(load_error("duplicate.yaml"), data("duplicate.yaml") +
                                              ":3:3: parameter 'test.count': set twice (first at " +
                                              data("duplicate.yaml") + ":2:3)");
}

TEST(ParameterServer, SyntaxErrorHasPosition) {
  const std::string e = load_error("syntax.yaml");
  EXPECT_EQ(e.rfind(data("syntax.yaml") + ":", 0), 0U) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

TEST(ParameterServer, MissingFile) {
  const std::string e = load_error("does_not_exist.yaml");
  EXPECT_NE(e.find("cannot open"), std::string::npos) << e;
}

TEST(ParameterServer, ErrorsAreCollectedAndNothingIsApplied) {
  ParameterServer p = make_server();
  const std::string text = "test:\n  count: 9\n  gain: -1\n  bogus: 1\n";
  try {
    p.load_yaml_string(text, "mem.yaml");
    FAIL() << "expected ParamError";
  } catch (const ParamError& e) {
    ASSERT_EQ(e.errors().size(), 2U) << e.what();
    EXPECT_EQ(e.errors()[0], "mem.yaml:3:9: parameter 'test.gain': -1.0 out of range [0.0, 10.0]");
    EXPECT_EQ(e.errors()[1], "mem.yaml:4:3: parameter 'test.bogus': unknown parameter");
  }
  EXPECT_EQ(p.get<std::int64_t>("test.count"), 3);  // the valid line was not applied either
}

TEST(ParameterServer, QuotedNumberIsNotANumber) {
  ParameterServer p = make_server();
  EXPECT_THROW(p.load_yaml_string("test:\n  gain: \"2.0\"\n", "q.yaml"), ParamError);
}

TEST(ParameterServer, Overrides) {
  ParameterServer p = make_server();
  p.apply_override("test.gain=2.5");
  EXPECT_DOUBLE_EQ(p.get<double>("test.gain"), 2.5);
  p.apply_override("test.gains=[1, 2]");
  EXPECT_EQ(p.get<std::vector<double>>("test.gains"), (std::vector<double>{1.0, 2.0}));
  EXPECT_THROW(p.apply_override("test.gain=20"), ParamError);
  EXPECT_THROW(p.apply_override("test.nope=1"), ParamError);
  EXPECT_THROW(p.apply_override("no_equals"), ParamError);
}

TEST(ParameterServer, DumpRoundTrips) {
  ParameterServer a = make_server();
  a.load_yaml_file(data("good.yaml"));
  a.set("test.gain", 0.1);  // not exactly representable: the dump must still round-trip
  a.set("test.label", std::string("with \"quotes\" and \\"));
  const std::string dump = a.dump_yaml();
  EXPECT_NE(dump.find("healthguard:\n  actuator:\n"), std::string::npos) << dump;
  ParameterServer b = make_server();
  b.load_yaml_string(dump, "dump.yaml");
  for (const auto* e : a.entries()) {
    const auto* f = b.find(e->name);
    ASSERT_NE(f, nullptr) << e->name;
    EXPECT_EQ(e->value, f->value) << e->name;
  }
}

TEST(ParameterServer, CrossParameterCheckNamesTheOrigin) {
  ParameterServer p = make_server();
  p.load_yaml_string("healthguard.battery.soc_low.clear: 0.2\n", "hg.yaml");
  try {
    (void)HealthguardConfig::from_params(p);
    FAIL() << "expected invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "hg.yaml:1:36: parameter 'healthguard.battery.soc_low.clear' (0.2) must be >= "
              "'healthguard.battery.soc_low.trip' (0.3, from default)");
  }
}

}  // namespace
}  // namespace msh::autonomy
