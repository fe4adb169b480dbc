// Scalar expressions in diagrams ("2*zeta*wn", "wn^2", "pi/4"), evaluated with muparser over the
// numeric scalar variables of a scope. Internal to the loader.
#pragma once

#include <set>
#include <string>

#include "superblock/host/diagram.hpp"
#include "superblock/sdk/error.hpp"

namespace superblock::detail {

// Evaluates `text` over the scalar variables of `scope` (plus the constants pi and e unless a
// variable shadows them). Throws Error: UnknownVariable (with a did-you-mean over the scope),
// Expression (parse error with muparser's message and position, a vector/matrix/string variable
// used as a scalar, more than one value) or ParamValue (result not finite). `where` locates it.
double evaluateExpression(const std::string& text, const Scope& scope, const Location& where);

// The names `text` uses as variables, without evaluating it. Used to order variable definitions;
// a malformed expression yields the names seen before the error (evaluation reports the error).
std::set<std::string> expressionNames(const std::string& text);

// [A-Za-z_][A-Za-z0-9_]* (with '-' also allowed after the first character when `allow_dash`).
// A loop, not std::regex: libstdc++'s regex recurses once per character and overflows the stack
// on long inputs (a 100 kB id crashed the loader).
bool isIdentifier(const std::string& s, bool allow_dash = false);

// Whether `name` can be bound as a muparser variable: an identifier of at most 100 characters
// (muparser's limit) that is not a muparser built-in function or operator name.
bool isExpressionName(const std::string& name);

}  // namespace superblock::detail
