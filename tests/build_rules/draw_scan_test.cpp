#include "draw_scan.hpp"

#include <gtest/gtest.h>

namespace msh::build_rules {
namespace {

int findings(const char* src) {
  return static_cast<int>(find_multi_draw_statements(src).size());
}

TEST(DrawScan, TwoDrawsInOneCallAreFound) {
  const auto f = find_multi_draw_statements(
      "void f() {\n  int a = 0;\n  v = Eigen::Vector2d(rng.uniform(0, 1),\n"
      "                      rng.uniform(0, 2));\n}\n");
  ASSERT_EQ(f.size(), 1U);
  EXPECT_EQ(f[0].line, 3);
  EXPECT_EQ(f[0].draws, 2);
}

TEST(DrawScan, OperandsOfArithmeticAndPointerMembersAreFound) {
  EXPECT_EQ(findings("x = rng_->normal() + rng_->normal();"), 1);
  EXPECT_EQ(findings("x = a * rngs.terrain.uniform() - b * rngs.terrain.uniform();"), 1);
  // Braced initialisation is sequenced in C++, but the rule is stricter on purpose.
  EXPECT_EQ(findings("Octave o{noise_rng.next_u64(), noise_rng.uniform()};"), 1);
}

TEST(DrawScan, PassingTheStreamCountsAsADraw) {
  EXPECT_EQ(findings("f.magnitude = k.draw(rng) + m.draw(rng);"), 1);
  EXPECT_EQ(findings("g(poisson(crater_rng, 2.0), crater_rng.uniform());"), 1);
  EXPECT_EQ(findings("g(sample(*rng_), sample(*rng_));"), 1);
}

TEST(DrawScan, OneDrawPerStatementPasses) {
  EXPECT_EQ(findings("const double a = rng.uniform();\nconst double b = rng.uniform();\n"
                     "v = Eigen::Vector2d(a, b);"),
            0);
  EXPECT_EQ(findings("for (int i = 0; i < 3; ++i) v[i] = rng_.normal();"), 0);
  EXPECT_EQ(findings("if (rng.bernoulli(p)) x = rng.normal();"), 0);
  EXPECT_EQ(findings("while (rng.uniform() < 0.5) { n += rng.uniform_index(3); }"), 0);
  // Declarations and constructions of a stream are not draws.
  EXPECT_EQ(findings("double draw(engine::Rng& rng, int n) const; Rng rng(seed);"), 0);
}

TEST(DrawScan, CommentsAndLiteralsAreIgnored) {
  EXPECT_EQ(findings("// x = f(rng.uniform(), rng.uniform());\nint y = 0;"), 0);
  EXPECT_EQ(findings("/* rng.a() rng.b() */ s = \"rng.uniform() rng.normal()\";"), 0);
  EXPECT_EQ(findings("s = R\"js(rng.uniform(); rng.normal() + rng.normal())js\";"), 0);
  EXPECT_EQ(findings("n = 1'000'000 + rng.uniform_index(3); c = 'r';"), 0);
}

TEST(DrawScan, LineNumbersSurviveBlankedComments) {
  const auto f = find_multi_draw_statements("/* one\ntwo\nthree */\nx = rng.a() * rng.b();\n");
  ASSERT_EQ(f.size(), 1U);
  EXPECT_EQ(f[0].line, 4);
}

}  // namespace
}  // namespace msh::build_rules
