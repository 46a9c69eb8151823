#pragma once
// The "one random draw per full expression" rule of DESIGN.md, checked on the source text.
//
// C++ leaves the order in which function arguments and the operands of + - * are evaluated
// unspecified, and GCC and Clang choose differently: `Vector2d(rng.uniform(), rng.uniform())`
// gives the two coordinates swapped from one compiler to the other. The scan is deliberately
// stricter than the language: it allows at most one draw per statement, braced initialisers
// included, so nobody has to reason about which forms happen to be sequenced.
//
// A statement is the text between `;`, `{` and `}`, with the header of an `if`, `while`, `for`
// or `switch` ending at its closing parenthesis. Comments, string, character and raw-string
// literals are blanked first. A draw is
//   - a member call on an object whose name contains "rng" (`rng.normal()`, `rng_->uniform(a, b)`),
//   - or a call that is passed such an object as a whole argument (`dist.draw(rng)`,
//     `poisson(crater_rng, mean)`): the callee may draw from it.
// Limits: a helper that draws from a member stream without being passed it (`noise() + noise()`)
// is not seen; such helpers take the stream as a parameter in our code for that reason.
#include <string>
#include <string_view>
#include <vector>

namespace msh::build_rules {

struct DrawFinding {
  int line = 0;           // 1-based line of the statement's first draw
  int draws = 0;          // draws found in that statement
  std::string statement;  // the statement, whitespace collapsed
};

/// Replaces comments and the contents of string/char/raw-string literals by spaces, keeping
/// newlines, so that line numbers survive.
std::string blank_comments_and_literals(std::string_view src);

/// Every statement of `src` with more than one draw.
std::vector<DrawFinding> find_multi_draw_statements(std::string_view src);

}  // namespace msh::build_rules
